#include <filesystem>
#include <iostream>

#include "cli/CommandLine.h"
#include "cli/Commands.h"
#include "common/ResourcePaths.h"
#include "reconsim/script/ScriptRunner.h"
#ifdef RECONSIM_HAVE_RENDER
#include "reconsim/render/OsteotomyBones.h"
#endif

namespace reconsim {

void add_run_command(CLI::App& app, int& status) {
  auto* command = app.add_subcommand(
      "run", "Run a Lua surgery script headless (sandboxed; see docs/lua-api.md)");
  struct Options {
    std::string script, out = "out";
    double timeout = 60.0;
    double max_memory_mb = 1024.0;
    std::vector<std::string> arguments;
    std::vector<std::string> read;
  };
  auto o = std::make_shared<Options>();
  command->add_option("SCRIPT", o->script, "the Lua script")->required();
  command->add_option("--out", o->out,
                      "the script's output folder: it writes only there, and relative paths it "
                      "writes land there (default: out)");
  command->add_option("--timeout", o->timeout, "stop the script after this many seconds")
      ->check(CLI::PositiveNumber);
  command->add_option("--max-memory", o->max_memory_mb, "the script's memory limit in MB")
      ->check(CLI::PositiveNumber);
  command->add_option("--read", o->read,
                      "a folder the script may also read below (repeatable), e.g. motion data")
      ->check(CLI::ExistingDirectory);
  command->add_option("ARGS", o->arguments, "after --: the script's arguments (its arg table)");
  command->callback([o, &status] {
    ScriptOptions options;
    options.output_dir = o->out;
    options.timeout_seconds = o->timeout;
    options.max_memory_bytes = static_cast<std::size_t>(o->max_memory_mb * 1024 * 1024);
    options.arguments = o->arguments;
    options.default_model = default_model_path();
#ifdef RECONSIM_HAVE_RENDER
    options.bone_cutter = render::cut_segment_bones;  // osteotomies cut the bones too
#endif
    options.read_dirs = {(std::filesystem::path(resource_dir()) / "models").string()};
    for (const std::string& folder : o->read) {
      options.read_dirs.push_back(std::filesystem::absolute(folder).lexically_normal().string());
    }
    options.libraries = program_lua_libraries();
    const ScriptResult result = ScriptRunner(options).run_file(o->script);
    if (!result.ok) std::cerr << result.error << "\n";
    status = result.ok ? 0 : 1;
  });
}

}  // namespace reconsim
