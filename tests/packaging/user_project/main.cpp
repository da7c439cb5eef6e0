// hexapod_listen [SECONDS]: waits for the gait controller's settings on the bus and prints the
// robot description it runs with and its control rate. Exits 1 if none comes in time.

#include <hexapod/channels.h>

#include <cstdlib>
#include <hexapod/gait_config_t.hpp>
#include <iostream>
#include <lcm/lcm-cpp.hpp>

namespace {

struct Listener {
  bool heard = false;
  void OnConfig(const lcm::ReceiveBuffer*, const std::string&, const hexapod::gait_config_t* c) {
    std::cout << "description " << c->description_path << "\n"
              << "control_rate_hz " << c->control_rate_hz << "\n";
    heard = true;
  }
};

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  lcm::LCM bus;
  if (!bus.good()) return 2;
  Listener listener;
  bus.subscribe(hexapod::channels::kGaitConfig, &Listener::OnConfig, &listener);
  for (int waited_ms = 0; !listener.heard && waited_ms < seconds * 1000; waited_ms += 100)
    bus.handleTimeout(100);
  return listener.heard ? 0 : 1;
}
