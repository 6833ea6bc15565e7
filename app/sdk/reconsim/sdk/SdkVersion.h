// The version of the tool-plugin API. A plugin states the API it was built for in
// its metadata ("api_version": "MAJOR.MINOR"); the host loads it only when the
// major numbers agree (minor versions only add). The IID carries the major version
// too, so a plugin of another major version never casts to this interface.
#pragma once

namespace reconsim::sdk {

inline constexpr int kApiMajor = 1;
inline constexpr int kApiMinor = 0;
inline constexpr const char* kApiVersion = "1.0";

}  // namespace reconsim::sdk

#define RECONSIM_TOOL_PLUGIN_IID "org.reconsim.ToolPlugin/1.0"
