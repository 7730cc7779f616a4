#pragma once
// World kind: the simulated surroundings of the robot (a target surface and how it moves), for
// runs without a real part: offline simulation, and a real or simulated controller in loopback.
//
// The core creates the world before the robot, the sensors and the modules, so the services it
// registers in its constructor exist when they are created (the simulated world "sim_world",
// sim_world.hpp, that sensors with `source: sim` cast their beams into). Every cycle the core
// calls advance() right after robot.receive(), before the modules, with the state the robot
// reported: the world takes its time from the stamp or the IPOC and the true flange pose from
// FIST, so the same world works behind every robot interface. The robot simulates only the robot.
//
// A world also writes what only a simulation knows (the plane's pose, the true tilt in a frame it
// is told about) as its own channels: no module reads simulation truth.
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/types.hpp>

namespace mint::sdk {

class World : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::world;

  // Once per cycle, after the robot's receive() (also when the state is marked not valid: the
  // flange is where it is, whatever the interface thinks of its packet). Returns ok, or stopped
  // when the world has ended (the end of a pattern): the core then ends the run and the robot is
  // sent Stop. No allocation, no lock, no blocking.
  Result advance(const RobotState& robot) noexcept {
    try {
      return on_advance(robot);
    } catch (...) {
      return Result::plugin_threw;
    }
  }

 protected:
  virtual Result on_advance(const RobotState& robot) = 0;
};

}  // namespace mint::sdk
