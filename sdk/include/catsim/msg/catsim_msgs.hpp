// catsim's own messages (no ROS package has them): Control, what the host takes on
// /catsim/control (the viewer's buttons, `catsim-topic pub`). Laid out for zero copy.
#pragma once

#include <catsim/msg/detail/define.hpp>

namespace catsim::msg {
namespace catsim_msgs {
/// a request to catsim-host: pause, resume, step (run `steps` ticks, then pause), or rtf
/// (pace at `rtf` times real time from now on; 0: as fast as possible)
struct Control {
  static constexpr uint8_t kPause = 1, kResume = 2, kStep = 3, kRtf = 4;
  uint8_t command{0};
  uint32_t steps{0};
  double rtf{0};
};
}  // namespace catsim_msgs

namespace ros_text {
inline constexpr const char* kcatsim_msgs_ControlMd5 = "6a831420bf4529a902719fcb780f5aff";
inline constexpr const char* kcatsim_msgs_ControlDef =
    R"catsim(# A request to catsim-host on /catsim/control: pause, resume, step (run steps ticks, then
# pause), or rtf (pace at this real-time factor from now on; 0: as fast as possible).
uint8 PAUSE=1
uint8 RESUME=2
uint8 STEP=3
uint8 RTF=4
uint8 command
uint32 steps
float64 rtf
)catsim";
}  // namespace ros_text
}  // namespace catsim::msg

CATSIM_DEF_(CATSIM_T_(catsim_msgs, Control), CATSIM_F_(catsim_msgs, Control, command),
            CATSIM_F_(catsim_msgs, Control, steps), CATSIM_F_(catsim_msgs, Control, rtf));
