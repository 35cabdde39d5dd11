#include "rigorpush/common/mcap.hpp"
#include "rigorpush/recorder/recording.hpp"
#include "rigorpush/recorder/replay_schedule.hpp"
#include "rigorpush/recorder/scene.hpp"
#include "rigorpush/recorder/scene_cdr.hpp"
#include "rigorpush/viewer/frame_store.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <unistd.h>

namespace {

using namespace rp::recorder;
using nlohmann::json;

SceneStatic square_world() {
  SceneStatic s;
  s.name = "test";
  s.width = 200;
  s.height = 100;
  s.obstacles = {{{50, 50}, {60, 50}, {60, 60}, {50, 60}}};
  s.object = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  s.buffered_object = {{-8, -8}, {8, -8}, {8, 8}, {-8, 8}};
  s.object_diameter = 14.14;
  s.robot_diameter = 4;
  return s;
}

SceneFrame frame_at(double x, std::uint32_t step) {
  SceneFrame f;
  f.step = step;
  f.object = {x, 20, 0};
  f.robots = {{1, 6, false, {x - 8, 20}}, {2, 0, false, {x, 40}}};
  return f;
}

TEST(Scene, AFoxgloveSceneUpdateHasEveryEntityInMetres) {
  SceneStatic s = square_world();
  s.plan = {{10, 20, 0}, {100, 20, 0}};
  SceneFrame f = frame_at(30, 7);
  f.targets = {{0, {20, 20}}};
  const json u = json::parse(foxglove_scene_update(s, f, 1'500'000'000ull));
  std::map<std::string, json> by_id;
  for (const auto& e : u["entities"]) by_id[e["id"]] = e;
  ASSERT_EQ(by_id.size(), 5u);  // workspace, path, object, robots, targets
  EXPECT_EQ(by_id["workspace"]["frame_id"], "rp_world");
  EXPECT_EQ(by_id["workspace"]["timestamp"]["sec"], 1);
  EXPECT_EQ(by_id["workspace"]["timestamp"]["nsec"], 500000000);
  EXPECT_EQ(by_id["workspace"]["lines"].size(), 2u);  // the walls and one obstacle
  EXPECT_DOUBLE_EQ(by_id["workspace"]["lines"][0]["points"][1]["x"].get<double>(), 200 * kFoxgloveMetresPerPx);
  EXPECT_EQ(by_id["path"]["lines"][0]["points"].size(), 2u);
  // M placed at its pose: its first vertex (-5, -5) at (25, 15) px.
  EXPECT_DOUBLE_EQ(by_id["object"]["lines"][0]["points"][0]["x"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(by_id["object"]["lines"][0]["points"][0]["y"].get<double>(), 0.15);
  ASSERT_EQ(by_id["robots"]["cylinders"].size(), 2u);
  // Robot 1 pushes (behaviour 6): its colour is the pushing colour.
  const json& c = by_id["robots"]["cylinders"][0]["color"];
  EXPECT_NEAR(c["g"].get<double>(), 0xa0 / 255.0, 1e-9);
  EXPECT_EQ(behavior_color(6), "#2ca02c");
  EXPECT_EQ(by_id["targets"]["spheres"].size(), 1u);
  // The schema names what the messages hold.
  const json schema = json::parse(foxglove_scene_update_schema());
  EXPECT_EQ(schema["title"], "foxglove.SceneUpdate");
  EXPECT_TRUE(schema["properties"]["entities"]["items"]["properties"].contains("cylinders"));
}

TEST(Scene, TheTrackerGivesDeviationProgressTaskAndTheLastStatus) {
  SceneTracker t(square_world());
  EXPECT_FALSE(t.last_frame());
  t.on_plan({{0, 20, 0}, {100, 20, 0}});
  t.on_status(2, 1, 4);
  SceneFrame f = t.on_world(frame_at(50, 3));
  EXPECT_NEAR(f.progress, 0.5, 1e-9);
  EXPECT_NEAR(f.deviation, 0.0, 1e-9);
  EXPECT_EQ(f.task, 1);
  EXPECT_EQ(f.tasks, 4);
  SceneFrame off = frame_at(60, 4);
  off.object.y = 23;
  EXPECT_NEAR(t.on_world(off).deviation, 3.0, 1e-9);
  t.on_status(3, 4, 4);
  ASSERT_TRUE(t.last_frame());
  EXPECT_EQ(t.last_frame()->phase, 3);
  EXPECT_EQ(t.last_frame()->step, 4u);
}

TEST(Scene, TheTargetBoardKeepsEachRobotsLastTargetsOnce) {
  TargetBoard b;
  b.set(1, {{0, {1, 1}}, {1, {2, 2}}});
  b.set(2, {{0, {1, 1}}});  // the same point told to two robots
  EXPECT_EQ(b.all().size(), 2u);
  b.set(1, {});
  EXPECT_EQ(b.all().size(), 1u);
}

TEST(SceneCdr, TopicsMapToTheirTypesAndRobots) {
  EXPECT_EQ(type_of_topic("rp/world"), "rp::msg::World");
  EXPECT_EQ(type_of_topic("rp/robot_12/state"), "rp::msg::RobotState");
  EXPECT_EQ(type_of_topic("rp/robot_12/gc_reply"), "rp::msg::GcReply");
  EXPECT_EQ(type_of_topic("rp/robot_command"), "rp::msg::RobotCommand");
  EXPECT_EQ(type_of_topic("rp/robot_x/state"), "");
  EXPECT_EQ(type_of_topic("rp/robot_1/other"), "");
  EXPECT_EQ(type_of_topic("/scene"), "");
  EXPECT_EQ(robot_of_topic("rp/robot_7/gc_reply"), 7);
  EXPECT_EQ(robot_of_topic("rp/robot_70000/state"), -1);
  EXPECT_EQ(robot_of_topic("rp/world"), -1);
}

TEST(SceneCdr, SamplesGoToCdrAndBackAndFeedTheTracker) {
  rp::msg::World w;
  w.step(42);
  w.object_position().x(10.5f);
  w.object_position().y(20.0f);
  rp::msg::RobotKinematics k;
  k.id(3);
  k.behavior(6);
  k.position().x(1.0f);
  w.robots().push_back(k);
  const std::string cdr = to_cdr(w);
  ASSERT_GE(cdr.size(), 4u);
  EXPECT_EQ(cdr.substr(0, 2), std::string("\0\1", 2));  // CDR, little-endian
  rp::msg::World back;
  ASSERT_TRUE(from_cdr(cdr, back));
  EXPECT_EQ(back.step(), 42u);
  SceneTracker t(square_world());
  const auto f = feed(t, "rp/world", cdr);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->step, 42u);
  ASSERT_EQ(f->robots.size(), 1u);
  EXPECT_EQ(f->robots[0].id, 3);
  bool bad = false;
  EXPECT_FALSE(feed(t, "rp/world", "\x00\x01", &bad));  // cut short
  EXPECT_TRUE(bad);
  EXPECT_FALSE(feed(t, "rp/contact", to_cdr(rp::msg::Contacts{})));
}

TEST(Recording, AChannelPerTopicASchemaPerTypeAndTheSceneBesideThem) {
  const std::string path = (std::filesystem::temp_directory_path() / ("rp_rec_" + std::to_string(getpid()) + ".mcap")).string();
  {
    Recording r(path, "module rp { };");
    r.set_scene(square_world(), "s.yaml", "name: s\n", 1);
    r.add_sample("rp/robot_1/state", "rp::msg::RobotState", "abcd", 10, 9);
    r.add_sample("rp/robot_2/state", "rp::msg::RobotState", "abcd", 11, 9);
    r.add_sample("rp/world", "rp::msg::World", "abcd", 12, 9);
    r.add_frame(square_world(), frame_at(1, 0), 12);
    r.add_plan("{}", 13);
    const auto counts = r.per_topic();
    EXPECT_EQ(counts.at("rp/robot_1/state"), 1u);
    EXPECT_EQ(counts.at("/scene"), 1u);
    r.close();
  }
  rp::mcap::Reader in(path);
  EXPECT_EQ(in.profile(), "rigorpush");
  EXPECT_EQ(in.schemas().size(), 3u);  // RobotState, World, foxglove.SceneUpdate
  EXPECT_EQ(in.channels().size(), 4u);
  EXPECT_EQ(in.channel("rp/robot_2/state")->schema_id, in.channel("rp/robot_1/state")->schema_id);
  EXPECT_EQ(in.channel("rp/world")->metadata.at("dds_type"), "rp::msg::World");
  EXPECT_EQ(in.schemas().at(in.channel("/scene")->schema_id).name, "foxglove.SceneUpdate");
  EXPECT_EQ(in.attachments().size(), 2u);
  std::remove(path.c_str());
}

std::vector<RecordedMessage> recorded_run() {
  // t ms: 0 plan, 1 fleet, then world steps 0..4 every 10 ms with a status at step 2.
  std::vector<RecordedMessage> m{{0, 0, -1, true}, {1, 1'000'000, -1, true}};
  for (int s = 0; s < 5; ++s) {
    m.push_back({2, static_cast<std::uint64_t>(10'000'000 * (s + 1)), s, false});
    if (s == 2) m.push_back({3, 35'000'000, -1, true});
  }
  return m;
}

TEST(ReplaySchedule, KeepsTheRecordedSpacingScaledByTheRate) {
  const auto s = replay_schedule(recorded_run(), 2.0, 0);
  ASSERT_EQ(s.size(), 8u);
  EXPECT_DOUBLE_EQ(s[0].at_seconds, 0.0);
  EXPECT_NEAR(s[2].at_seconds, 0.005, 1e-12);  // 10 ms recorded at twice the speed
  EXPECT_NEAR(s[7].at_seconds, 0.025, 1e-12);
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_GT(s[i].index, s[i - 1].index);
}

TEST(ReplaySchedule, FromAStepSendsTheLatchedStateFirst) {
  const auto s = replay_schedule(recorded_run(), 1.0, 3);
  // plan, fleet, status (latched, before step 3) at 0 s; then steps 3 and 4.
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].index, 0u);
  EXPECT_EQ(s[1].index, 1u);
  EXPECT_EQ(s[2].index, 5u);
  EXPECT_DOUBLE_EQ(s[2].at_seconds, 0.0);
  EXPECT_EQ(s[3].index, 6u);  // step 3 at 0 s
  EXPECT_DOUBLE_EQ(s[3].at_seconds, 0.0);
  EXPECT_NEAR(s[4].at_seconds, 0.010, 1e-12);
}

TEST(ReplaySchedule, RefusesABadRateOrAStepPastTheEnd) {
  EXPECT_THROW(replay_schedule(recorded_run(), 0.0, 0), std::invalid_argument);
  try {
    replay_schedule(recorded_run(), 1.0, 9);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("last world step is 4"), std::string::npos) << e.what();
  }
}

TEST(FrameStore, APageGetsTheSceneThenFramesInBatchesThenTheEnd) {
  rp::viewer::FrameStore store(false);
  rp::viewer::PageCursor page;
  store.append("{\"step\":0}");
  EXPECT_TRUE(page.next(store, 10).empty());  // nothing to draw frames in yet
  store.set_still("{\"name\":\"s\"}");
  for (int i = 1; i < 5; ++i) store.append("{\"step\":" + std::to_string(i) + "}");
  auto m = page.next(store, 3);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(json::parse(m[0])["type"], "scene");
  EXPECT_FALSE(json::parse(m[0])["live"].get<bool>());
  const json f = json::parse(m[1]);
  EXPECT_EQ(f["first"], 0);
  EXPECT_EQ(f["frames"].size(), 3u);
  store.finish();
  m = page.next(store, 3);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(json::parse(m[0])["frames"][1]["step"], 4);
  EXPECT_EQ(json::parse(m[1])["type"], "end");
  EXPECT_TRUE(page.next(store, 3).empty());
  store.set_still("{\"name\":\"with plan\"}");  // a changed scene is sent again
  m = page.next(store, 3);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(json::parse(m[0])["scene"]["name"], "with plan");
}

}  // namespace
