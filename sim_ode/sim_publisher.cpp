// The simulator process's publisher (sim_publisher.h).
#include "sim_ode/sim_publisher.h"

#include "sim_ode/sim_lcm.h"

namespace hexapod::sim {

void SimPublisher::Publish(const Observation& o) {
  states_.Publish(ToJointState(o));
  imu_.Publish(ToImu(o));
  truth_.Publish(ToTruth(o));
  if (o.gps) gps_.Publish(ToGps(o));
}

void SimPublisher::PublishStatus(const Simulator& sim, const RunInfo& run,
                                 const bus::CommandGate& gate) {
  sim_status_t s{};
  s.utime = SimMicros(sim.time_s());
  s.tick = sim.tick();
  s.commands_received = gate.admitted() + gate.reject_total();
  s.commands_applied = sim.counters().applied;
  s.lockstep_timeouts = run.lockstep_timeouts;
  bus::ReportGate(gate, CoreRejects(sim, run), &s);
  status_.Publish(s);
}

void SimPublisher::PublishSettings(const Simulator& sim, sim_settings_t settings) {
  settings.utime = SimMicros(sim.time_s());
  settings.tick = sim.tick();
  settings_.Publish(std::move(settings));
}

}  // namespace hexapod::sim
