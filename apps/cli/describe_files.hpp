#pragma once

#include <iosfwd>
#include <string>

namespace rtplan::cli {

/// `rtplan describe map.yaml`: a ROS map_server map as rtplan reads it (cells per state,
/// merged boxes, extent, free area) and a scenario template on it to start from.
void describeMapFile(const std::string& yamlPath, std::ostream& out);

/// `rtplan describe file.json`: a scenario file's world and task in a few lines.
void describeScenarioFile(const std::string& path, std::ostream& out);

}  // namespace rtplan::cli
