#pragma once

// A sweep's plan: everything a point needs to run, on this machine or on any node of a
// cluster: the command script and the base configs as text, the axes, the mission length
// and the start pose. The sweep directory keeps it as sweep.json; each point's result names
// the plan's fingerprint, so results of another plan are never mixed in.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/axis.h"
#include "sweep/mission.h"
#include "sweep/settings.h"

namespace hexapod::sweep {

struct SweepPlan {
  std::string script_source;  // the script's file name, for messages
  std::string script_text;
  ConfigTexts configs;
  std::vector<Axis> axes;
  double duration_s = 0;       // sim time per point; 0 = the script's end
  std::string start = "home";  // "home" (standing) or "rest"
};

/// The plan as canonical JSON text (same plan, same bytes).
std::string PlanJson(const SweepPlan& plan);
/// Reads PlanJson's text back; `source` names it in errors. Throws SweepError.
SweepPlan ParsePlanJson(std::string_view text, std::string_view source);
/// 16 hex digits naming the plan (FNV-1a of PlanJson).
std::string PlanFingerprint(const SweepPlan& plan);

/// Checks what can be checked before running anything: the script parses, the start pose
/// is known, and every point's settings make a valid configuration. Throws SweepError or
/// ConfigError naming the file, the key and the value.
void CheckPlan(const SweepPlan& plan);

/// The mission of point `index`. Throws as CheckPlan does.
MissionSetup PointMission(const SweepPlan& plan, size_t index);

}  // namespace hexapod::sweep
