// A closed-loop run: the simulated LM and Moon (vehicle::World), the emulated AGC (agc::Machine
// with the lmg::exec Executive on it) and the coupling between them, advanced together interval
// by interval on the integer master clock. The flight software attaches to executive() (its jobs,
// tasks and interrupt routines) and to the DAP stand-in (setDapSource); attachLgc() loads its
// keyboard-and-display side (programs::Lgc: Pinball, the display glue, V37's program table, the
// erasable registry). Crew inputs and tests act through at() with both sides at the same MCT
// (DSKY keys: machine().keyPress, PRO: machine().setDiscrete(chan::kChan32, ch32::kProceed));
// telemetry watches through addIntervalHook().
// The same inputs give the same run, bit for bit.
#pragma once

#include <lmg/agc/machine.hpp>
#include <lmg/executive/executive.hpp>
#include <lmg/programs/lgc.hpp>
#include <lmg/tools/coupling.hpp>
#include <lmg/tools/run_setup.hpp>
#include <lmg/vehicle/world.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace lmg::tools {

/// The LM DAP's jet firings in a run with the DAP's load on (CouplingConfig::dapPassMct):
/// TJETLAW's firing passes by axis, short (ended by a T6RUPT) or long (FULLTIME).
struct DapJetStats {
    std::uint64_t pShort = 0, pLong = 0;   //!< P axis
    std::uint64_t uvShort = 0, uvLong = 0; //!< U and V axes together
    std::uint64_t t6rupts = 0;
};

class Simulation {
  public:
    /// A run built from a mission (buildRun): the AGC clock is set, the radar powered as the
    /// mission says, and an approach start begins with the engine burning.
    explicit Simulation(const RunSetup& setup);
    /// A run from a bare vehicle configuration (tests, tools). The state's time must be 0.
    Simulation(const vehicle::WorldConfig& world, const vehicle::InitialState& initial,
               const CouplingConfig& coupling = {}, double agcClockS = 0);
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    agc::Machine& machine() { return machine_; }
    const agc::Machine& machine() const { return machine_; }
    exec::Executive& executive() { return exec_; }
    const exec::Executive& executive() const { return exec_; }
    vehicle::World& world() { return world_; }
    const vehicle::World& world() const { return world_; }
    Coupling& coupling() { return coupling_; }
    const Coupling& coupling() const { return coupling_; }
    /// Loads programs::Lgc onto the executive (once): KEYRUPT1, T4RUPT's display side, Pinball's
    /// jobs and tasks, the restart hook, V37's table, the erasable registry. Pinball starts as
    /// after a fresh start (DSPTAB blank and due); the executive is not restarted.
    programs::Lgc&
    attachLgc(programs::pinball::Luminary version = programs::pinball::Luminary::L099);
    /// The attached Lgc, or nullptr.
    programs::Lgc* lgc() { return lgc_.get(); }
    /// The initial conditions the flight software is to be loaded with (mission runs only).
    const std::optional<AgcInitialConditions>& initialConditions() const { return agcInit_; }

    /// The common MCT of both sides.
    Mct now() const { return coupling_.now(); }
    /// Runs both sides to MCT t (>= now()).
    void runUntil(Mct t);
    void runFor(Mct dt) { runUntil(now() + dt); }

    /// Runs `action` when both sides are at MCT t (>= now()). Actions due at the same MCT run in
    /// the order they were scheduled. A step boundary is made there, so an action acts on the
    /// vehicle and on the machine at exactly t.
    void at(Mct t, std::function<void(Simulation&)> action);
    /// Called after every interval with both sides at its end (telemetry, monitors).
    void addIntervalHook(std::function<void(Simulation&)> hook) {
        hooks_.push_back(std::move(hook));
    }
    /// Scheduled actions not yet run.
    std::size_t pendingActions() const { return actions_.size(); }

    /// Keeps every input the coupling gives the vehicle from now on (call before running).
    void recordInputs() { coupling_.setInputLog(&inputs_); }
    const std::vector<WorldInput>& inputLog() const { return inputs_; }
    /// The truth at any MCT, rebuilt from the initial state and the recorded inputs (the
    /// comparison of the navigation at PIPTIME with the vehicle).
    TruthReplay truthReplay() const { return TruthReplay(worldConfig_, initial_, inputs_); }

    /// The DAP's jet firings so far.
    const DapJetStats& dapJetStats() const { return jetStats_; }

  private:
    struct Action {
        Mct at;
        std::uint64_t seq;
        std::function<void(Simulation&)> fn;
    };
    void runDueActions();

    vehicle::WorldConfig worldConfig_;
    vehicle::InitialState initial_;
    std::vector<WorldInput> inputs_;
    agc::Machine machine_;
    exec::Executive exec_;
    vehicle::World world_;
    Coupling coupling_;
    std::optional<AgcInitialConditions> agcInit_;
    std::vector<Action> actions_; //!< min-heap on (at, seq)
    std::uint64_t seq_ = 0;
    DapJetStats jetStats_;
    std::vector<std::function<void(Simulation&)>> hooks_;
    Mct gridNext_ = 0; //!< runUntil's next step-grid point: (now / step + 1) * step for its now
    Mct gridStep_ = 0; //!< and the step it was computed with
    std::unique_ptr<programs::Lgc> lgc_; //!< last: it is uninstalled before the executive goes
};

} // namespace lmg::tools
