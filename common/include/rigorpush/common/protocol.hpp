#pragma once
// The codes that travel in the DDS samples (idl/rigorpush.idl), as C++ enums
// the pure cores use. Values are part of the wire protocol: append only.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rp {

/// s per time-step (DESIGN.md: one time-step is 1/60 s).
inline constexpr double kStepSeconds = 1.0 / 60.0;

enum class Specialty : std::uint8_t { Pusher = 0, LeftAdjuster = 1, RightAdjuster = 2 };
inline constexpr std::array<Specialty, 3> kSpecialties{Specialty::Pusher, Specialty::LeftAdjuster,
                                                       Specialty::RightAdjuster};
constexpr std::string_view to_string(Specialty s) {
  switch (s) {
    case Specialty::Pusher:
      return "pusher";
    case Specialty::LeftAdjuster:
      return "left_adjuster";
    case Specialty::RightAdjuster:
      return "right_adjuster";
  }
  return "?";
}

enum class RunPhase : std::uint8_t { WaitingRobots = 0, Planning = 1, Running = 2, Completed = 3, Failed = 4 };
constexpr bool is_terminal(RunPhase p) { return p == RunPhase::Completed || p == RunPhase::Failed; }

enum class TaskType : std::uint8_t { None = 0, Push = 1, Rotate = 2, Reposition = 3, Done = 4 };
constexpr std::string_view to_string(TaskType t) {
  switch (t) {
    case TaskType::None:
      return "none";
    case TaskType::Push:
      return "push";
    case TaskType::Rotate:
      return "rotate";
    case TaskType::Reposition:
      return "reposition";
    case TaskType::Done:
      return "done";
  }
  return "?";
}

/// Sub-tasks that take priority over the current task (thesis §4.1).
enum class SubTask : std::uint8_t {
  None = 0,
  DriftedRight = 1,   ///< C is right of its segment: right adjusters push at r_a (realignment)
  DriftedLeft = 2,    ///< C is left of its segment: left adjusters push at l_a (realignment)
  TurnedCw = 3,       ///< M turned clockwise off its heading: left adjusters push at r_o (reorientation)
  TurnedCcw = 4,      ///< M turned counter-clockwise: left adjusters push at l_o (reorientation)
  TemporaryPush = 5,  ///< re-centre M on p_i during a rotation (Alg. 4.6)
};
constexpr std::string_view to_string(SubTask s) {
  switch (s) {
    case SubTask::None:
      return "none";
    case SubTask::DriftedRight:
      return "drifted_right";
    case SubTask::DriftedLeft:
      return "drifted_left";
    case SubTask::TurnedCw:
      return "turned_cw";
    case SubTask::TurnedCcw:
      return "turned_ccw";
    case SubTask::TemporaryPush:
      return "temporary_push";
  }
  return "?";
}

/// Stabilizer points (thesis Figures 18-21), by the names the thesis uses.
enum class PointType : std::uint8_t {
  PushBalance = 0,   ///< p_u
  PushRest = 1,      ///< p_r
  LeftBalance = 2,   ///< l_a
  LeftRest = 3,      ///< l_ar
  RightBalance = 4,  ///< r_a
  RightRest = 5,     ///< r_ar
  LeftOrientL = 6,   ///< l_o
  LeftOrientR = 7,   ///< r_o
  LeftRotCcw = 8,    ///< l_r
  LeftRotCw = 9,     ///< l_l
  RightRotCcw = 10,  ///< r_r
  RightRotCw = 11,   ///< r_l
  Count = 12,
};
constexpr std::string_view to_string(PointType p) {
  constexpr std::array<std::string_view, 12> names{"p_u", "p_r", "l_a", "l_ar", "r_a", "r_ar",
                                                   "l_o", "r_o", "l_r", "l_l",  "r_r", "r_l"};
  const auto i = static_cast<std::size_t>(p);
  return i < names.size() ? names[i] : "?";
}

/// The rest point a robot of specialty `s` waits at (p_r, l_ar, r_ar).
constexpr PointType rest_point_of(Specialty s) {
  switch (s) {
    case Specialty::Pusher:
      return PointType::PushRest;
    case Specialty::LeftAdjuster:
      return PointType::LeftRest;
    case Specialty::RightAdjuster:
      return PointType::RightRest;
  }
  return PointType::PushRest;
}

/// The balance point a robot of specialty `s` pushes at (p_b, l_ab, r_ab).
constexpr PointType balance_point_of(Specialty s) {
  switch (s) {
    case Specialty::Pusher:
      return PointType::PushBalance;
    case Specialty::LeftAdjuster:
      return PointType::LeftBalance;
    case Specialty::RightAdjuster:
      return PointType::RightBalance;
  }
  return PointType::PushBalance;
}

/// The rotation point an adjuster of `s` pushes at in a couple that turns M
/// counter-clockwise (`ccw`) or clockwise (l_r / l_l, r_r / r_l).
constexpr PointType couple_point_of(Specialty s, bool ccw) {
  if (s == Specialty::LeftAdjuster) return ccw ? PointType::LeftRotCcw : PointType::LeftRotCw;
  return ccw ? PointType::RightRotCcw : PointType::RightRotCw;
}

/// Query bits of a gc_request.
namespace query {
inline constexpr std::uint8_t kRegister = 1;
inline constexpr std::uint8_t kTask = 2;
inline constexpr std::uint8_t kTargets = 4;
inline constexpr std::uint8_t kVisibility = 8;
inline constexpr std::uint8_t kRepositionPath = 16;
inline constexpr std::uint8_t kTaxiPath = 32;
inline constexpr std::uint8_t kCollision = 64;
}  // namespace query

/// Step stamp of a request that belongs to no time-step (registration).
inline constexpr std::uint32_t kNoStep = 0xFFFFFFFFu;

/// FleetFull: the run already has scenario::kMaxRobots robots; this one
/// is not registered and leaves. Lost: the physics server declared this
/// robot lost (silent longer than the lost-robot timeout, e.g. its host
/// cut off); the run went on without it, and it leaves when it hears so.
enum class ReplyStatus : std::uint8_t {
  Ok = 0,
  UnknownRobot = 1,
  RunOver = 2,
  NotRegistered = 3,
  FleetFull = 4,
  Lost = 5
};

/// Robot behaviours (thesis §4.3.1) as reported in commands and world samples.
enum class Behavior : std::uint8_t {
  Waiting = 0,  ///< no behaviour active: parked
  Taxiing = 1,
  Avoiding = 2,
  Repositioning = 3,
  Reorientation = 4,
  Realignment = 5,
  Pushing = 6,
  Rotating = 7,
  Count = 8,
};
constexpr std::string_view to_string(Behavior b) {
  constexpr std::array<std::string_view, 8> names{"waiting",       "taxiing",     "avoiding", "repositioning",
                                                  "reorientation", "realignment", "pushing",  "rotating"};
  const auto i = static_cast<std::size_t>(b);
  return i < names.size() ? names[i] : "?";
}

namespace command_flags {
inline constexpr std::uint8_t kSpin = 1;
inline constexpr std::uint8_t kBoost = 2;
}  // namespace command_flags

enum class ContactKind : std::uint8_t { RobotRobot = 0, RobotObject = 1, RobotObstacle = 2, ObjectObstacle = 3 };
inline constexpr std::uint16_t kNoRobot = 0xFFFF;

/// Planner names rp/plan_request accepts (and a scenario's planner.algorithm).
inline constexpr std::array<std::string_view, 5> kPlannerNames{"dijkstra", "astar", "ompl:rrtconnect", "ompl:rrtstar",
                                                               "ompl:prmstar"};
/// "dijkstra, astar, ..." for messages and help texts.
inline std::string planner_name_list() {
  std::string out;
  for (std::string_view n : kPlannerNames) (out += out.empty() ? "" : ", ") += n;
  return out;
}

}  // namespace rp
