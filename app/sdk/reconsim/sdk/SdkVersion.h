// The version of the tool-plugin API. A plugin states the API it was built for in
// its metadata ("api_version": "MAJOR.MINOR"); the host loads it only when the
// major numbers agree (minor versions only add). The IID carries the major version
// too, so a plugin of another major version never casts to this interface.
#pragma once

namespace reconsim::sdk {

inline constexpr int kApiMajor = 1;
inline constexpr int kApiMinor = 2;
inline constexpr const char* kApiVersion = "1.2";

}  // namespace reconsim::sdk

// The IID stays "/1.0" through the 1.x versions: a plugin built for 1.0 still
// casts to the interface of a 1.1 host.
#define RECONSIM_TOOL_PLUGIN_IID "org.reconsim.ToolPlugin/1.0"
