// Flying the landing footprint in-process (`lmguide footprint --mission M`, docs/analysis.md):
// each grid site is one closed-loop landing (openSession and the Driver, as `lmguide run` flies
// it) whose crew hands the simulated commander the site within the paper's first 15 s of the
// approach phase, judged by evaluateObjectives on its own telemetry.
#pragma once

#include <lmg/tools/calc.hpp>
#include <lmg/tools/crew_script.hpp>
#include <lmg/tools/footprint.hpp>
#include <lmg/tools/mission.hpp>
#include <lmg/tools/objectives.hpp>

namespace lmg::tools {

/// When the commander is handed the site, seconds after the approach phase starts: T+5 for an
/// approach start (the run starts in P64), P64 +5 for an orbit start. Within Klumpp 1968's
/// "first 15 s" of the approach phase.
inline constexpr double kFootprintCommanderDelayS = 5;

/// The crew script that flies the site (downrange, crossrange + right, ft from the original site).
/// Approach start: PRO on the flashing V06 N64, `AT T+5 COMMANDER SITE dr cr`, P68 after
/// touchdown (the script scripts/footprint_grid.sh writes). Orbit start: the mission's own crew
/// script with its LPD clicks (and the THEN lines chained to them) and any COMMANDER lines
/// removed, and `WHEN P64 +5 COMMANDER SITE dr cr` added. Throws InputError if the mission's
/// crew script does not read or parse, or if the start kind is neither.
crew::Script footprintCrewScript(const Mission& m, double downrangeFt, double crossrangeFt);

/// Flies one site and judges it: landed (the run's result), objectivesMet (landed and
/// evaluateObjectives().passed(): every objective PASS or INFO), the FAIL ids, and missFt from
/// the touchdown to the case's site. Depends on the mission, the arithmetic and the case alone.
SiteOutcome flyFootprintCase(const Mission& m, calc::Arith arith, const FootprintCase& c,
                             const ObjectiveLimits& limits = {});

/// A FlyCaseFn for runFootprint; `m` must outlive it.
FlyCaseFn footprintFlight(const Mission& m, calc::Arith arith, const ObjectiveLimits& limits = {});

/// H0, the altitude above the terrain at the start of the approach phase: the mission's
/// start.altitudeFt for an approach start; for an orbit start, the altitude at the first P64
/// telemetry row of the undesignated landing (the mission's script without LPD clicks). Throws
/// InputError if that landing never reaches P64.
double footprintH0Ft(const Mission& m, calc::Arith arith);

/// The reference for objective 1 (Klumpp 1968: "the preplanned trajectory (unredesignated) [uses]
/// minimum fuel consistent with visibility constraints"): flies the mission's undesignated
/// landing (its crew script without LPD clicks and commander) and returns its delta_v_used_fps
/// at the approach terminus. Throws InputError if that landing never reaches P64 or the value is
/// missing.
double undesignatedDeltaVFps(const Mission& m, calc::Arith arith);

} // namespace lmg::tools
