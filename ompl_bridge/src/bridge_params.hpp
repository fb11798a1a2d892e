#pragma once

// The parameters of an `ompl.<Name>` planner: the OMPL planner's own ParamSet, read from an
// instance and declared in rtplan's schema (so `rtplan describe` lists them and `--set`
// validates them), plus the bridge's `rtplan_*` settings.

#include <string>

#include <ompl/base/Planner.h>

#include "ompl_planner.hpp"
#include "ompl_planners.hpp"
#include "rtplan/framework/params.hpp"

namespace rtplan::ompl_bridge {

inline constexpr const char* kIterationsKey = "rtplan_iterations";
inline constexpr const char* kReplanKey = "rtplan_replan";
inline constexpr const char* kFreeSpaceVolumeKey = "rtplan_free_space_volume";

/// The schema of one planner: its OMPL parameters (type, default and the range of OMPL's range
/// suggestion), then the bridge's settings.
ParamSchema omplSchema(const OmplPlannerSpec& spec);

BridgeSettings bridgeSettings(const ParamSet& params);
/// The OMPL parameters whose value did not come from the schema's default, as OMPL spells
/// them (booleans 0/1). Defaults are left to OMPL: some depend on the space (ranges).
ParamOverrides omplOverrides(const ParamSet& params);
/// Sets them on a planner; a value OMPL refuses is a ConfigError naming `owner` and the key.
void applyOmplParams(ompl::base::Planner& planner, const ParamOverrides& values,
                     const std::string& owner);

}  // namespace rtplan::ompl_bridge
