#include "launch/supervisor.h"

#include <sys/wait.h>

#include <chrono>
#include <cstring>

namespace hexapod::launch {

int Supervise(const Profile& profile, const LaunchBus& bus, const std::function<int()>& stop_signal,
              const EmitLine& emit) {
  auto Say = [&](const std::string& line) { emit("launch", line); };
  std::vector<Running> procs;
  for (const ProcessSpec& spec : profile.processes) {
    Running r;
    r.spec = spec;
    r.argv = spec.command;
    r.argv[0] = ResolveProgram(r.argv[0]);
    for (std::string& a : BusArgsFor(spec, bus)) r.argv.push_back(std::move(a));
    procs.push_back(std::move(r));
  }
  Say("profile " + profile.name + ": " + profile.description);
  for (Running& r : procs) {
    Start(r, emit);
    if (r.spec.ready_when.empty()) continue;
    // The processes after it start once it says it is ready (a logger subscribed before the
    // first message is published), or after 5 s.
    bool ready = false;
    const EmitLine watch = [&](const std::string& name, const std::string& line) {
      if (name == r.spec.name && line.find(r.spec.ready_when) != std::string::npos) ready = true;
      emit(name, line);
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!ready && !stop_signal() && std::chrono::steady_clock::now() < deadline)
      PumpOutput(procs, 50, watch);
    if (!ready) Say(r.spec.name + " did not say it is ready within 5 s: starting the others");
  }

  bool stop_all = false;
  int exit_code = 0;
  while (!stop_all) {
    if (int sig = stop_signal()) {
      Say(std::string("received ") + strsignal(sig) + ": stopping");
      break;
    }
    PumpOutput(procs, 100, emit);
    for (auto [i, status] : Reap(procs, emit)) {
      Running& r = procs[i];
      const bool failed = !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
      Say(r.spec.name + " " + Describe(status));
      if (!failed && r.spec.exit_stops_all) {
        Say(r.spec.name + " finished: stopping the launch");
        r.done = true;
        stop_all = true;
        continue;
      }
      // A process that ran for a while before failing starts its back-off afresh.
      if (failed) r.crashes = (Now() - r.started_at > 30.0) ? 1 : r.crashes + 1;
      const double delay = RestartDelay(r.spec, failed, r.crashes);
      if (delay < 0) {
        r.done = true;
        if (failed && r.spec.exit_stops_all) exit_code = 1;
        continue;
      }
      Say("restarting " + r.spec.name + " in " + std::to_string(delay) + " s");
      r.restart_at = Now() + delay;
    }
    for (auto& r : procs)
      if (r.pid <= 0 && !r.done && r.restart_at >= 0 && Now() >= r.restart_at) Start(r, emit);
    bool any = false;
    for (auto& r : procs) any |= !r.done;
    if (!any) {
      Say("no process left");
      break;
    }
  }
  for (size_t i : StopOrder(profile)) StopOne(procs, i, emit);
  Say("all stopped");
  return exit_code;
}

}  // namespace hexapod::launch
