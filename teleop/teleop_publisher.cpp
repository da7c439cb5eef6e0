#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "teleop/runners.h"

namespace hexapod::teleop {

TeleopPublisher::TeleopPublisher(lcm::LCM& lcm, std::string sender,
                                 const bus::RobotChannels& channels,
                                 std::optional<bus::Signer> signer)
    : sender_(std::move(sender)),
      signer_(std::move(signer)),
      teleop_(lcm, channels(channels::kTeleop)),
      gamepad_(lcm, channels(channels::kGamepad)) {}

void TeleopPublisher::Teleop(teleop_cmd_t cmd, int64_t utime) {
  cmd.utime = utime;
  cmd.sender = sender_;
  teleop_.Publish(std::move(cmd), [this](teleop_cmd_t* m, const std::string& channel) {
    if (signer_) signer_->Sign(m, channel, bus::WallTimeMicros());
  });
}

void TeleopPublisher::Gamepad(gamepad_t raw, int64_t utime) {
  raw.utime = utime;
  raw.sender = sender_;
  gamepad_.Publish(std::move(raw));
}

void PublishGoodbye(RunContext& ctx, teleop_cmd_t last) {
  MakeNeutral(&last);
  last.mode_request = teleop_cmd_t::MODE_RELEASE;
  ctx.pub->Teleop(last, bus::WallTimeMicros());
}

}  // namespace hexapod::teleop
