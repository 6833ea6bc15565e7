// reconsim_make_bones: writes the surrogate bone surfaces of a model (by default the shipped
// Delp 1990 lower limb) as SIMM bone files into a folder.
//
//   reconsim_make_bones [--model FILE.jnt] [--force] OUTPUT_FOLDER
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "reconsim/geometry/SurrogateBones.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/io/ParseError.h"

namespace {

constexpr const char* kUsage =
    "usage: reconsim_make_bones [--model FILE.jnt] [--force] OUTPUT_FOLDER\n"
    "Writes the surrogate bone surfaces (sacrum, r_pelvis, r_femur, r_tibia, r_fibula, r_pat,\n"
    "r_talus, r_foot, r_bofoot; NORM_ASCII .asc files) of the model into OUTPUT_FOLDER.\n"
    "Existing files are kept unless --force is given.\n"
    "The default model is " RECONSIM_DEFAULT_MODEL "\n";

}  // namespace

int main(int argc, char** argv) {
  std::string model_path = RECONSIM_DEFAULT_MODEL;
  std::string folder;
  bool force = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--force") {
      force = true;
    } else if (arg == "--model") {
      if (++i == argc) {
        std::fputs("reconsim_make_bones: error: --model needs a file\n", stderr);
        return 2;
      }
      model_path = argv[i];
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "reconsim_make_bones: error: unknown option '%s'\n%s", arg.c_str(),
                   kUsage);
      return 2;
    } else if (folder.empty()) {
      folder = arg;
    } else {
      std::fprintf(stderr, "reconsim_make_bones: error: unexpected argument '%s'\n%s", arg.c_str(),
                   kUsage);
      return 2;
    }
  }
  if (folder.empty()) {
    std::fprintf(stderr, "reconsim_make_bones: error: no output folder given\n%s", kUsage);
    return 2;
  }
  try {
    const reconsim::LoadedModel loaded = reconsim::load_model(model_path);
    const std::vector<reconsim::SurrogateBone> bones = reconsim::make_surrogate_bones(loaded.model);
    const std::vector<std::string> paths = reconsim::write_surrogate_bones(bones, folder, force);
    for (std::size_t i = 0; i < bones.size(); ++i) {
      std::error_code ec;
      const auto bytes = std::filesystem::file_size(paths[i], ec);
      std::printf("%s: %zu vertices, %zu triangles, %llu bytes\n", paths[i].c_str(),
                  bones[i].mesh.vertices.size(), bones[i].mesh.polygons.size(),
                  static_cast<unsigned long long>(ec ? 0 : bytes));
    }
  } catch (const reconsim::ParseError& e) {
    std::fprintf(stderr, "reconsim_make_bones: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reconsim_make_bones: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
