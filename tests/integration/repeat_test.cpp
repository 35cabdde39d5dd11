// Noise and repeatability (issue 17): the real launch scripts and
// executables. A noisy run is reproducible for its seed and another seed is
// another run; repeat.sh writes its tables and the thesis's Figures 52-55.

#include "system_helpers.hpp"

#include <regex>

namespace {

const std::string kNoisy = "--scenario tests/integration/scenarios/corridor_noisy.yaml --robots 3 --domain 72";

std::string trace_of(const std::string& name) { return read_file(fs::path(kRuns) / name / "trace.csv"); }

std::ptrdiff_t matches(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator());
}

}  // namespace

TEST(Noise, ASeedGivesOneNoisyRunAndAnotherSeedAnother) {
  const RunResult a = run_experiment("noise_a", kNoisy + " --seed 3");
  const RunResult b = run_experiment("noise_b", kNoisy + " --seed 3");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string ta = trace_of("noise_a");
  ASSERT_GT(ta.size(), 1000u);
  EXPECT_TRUE(ta == trace_of("noise_b")) << "two noisy runs of one seed differ";
  EXPECT_EQ(a.summary["sensing"], b.summary["sensing"]);
  // On another transport too: the noise is a function of (seed, step, id),
  // not of the order samples arrive in.
  const RunResult udp = run_experiment("noise_udp", kNoisy + " --seed 3 --transport udp");
  ASSERT_EQ(udp.exit_code, 0) << udp.output;
  EXPECT_TRUE(ta == trace_of("noise_udp")) << "the noisy run differs over UDP";

  // The noise is on: the controller filtered a camera that erred.
  const json& se = a.summary["sensing"];
  EXPECT_EQ(se["position_noise"].get<double>(), 0.5);
  EXPECT_EQ(se["force_noise"].get<double>(), 0.05);
  EXPECT_TRUE(se["filter"].get<bool>());
  EXPECT_GT(se["filter_gain"]["position"].get<double>(), 0.0);
  EXPECT_LT(se["filter_gain"]["position"].get<double>(), 1.0);

  const RunResult c = run_experiment("noise_c", kNoisy + " --seed 4");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_FALSE(ta == trace_of("noise_c")) << "another seed gave the same noisy run";

  // The same seed without the noise is another run too: the noise, not only
  // the seed's spawn jitter, changed it.
  const RunResult exact =
      run_experiment("noise_exact", "--scenario scenarios/corridor.yaml --robots 3 --domain 72 --seed 3");
  ASSERT_EQ(exact.exit_code, 0) << exact.output;
  EXPECT_FALSE(ta == trace_of("noise_exact"));
  EXPECT_FALSE(exact.summary["sensing"]["filter"].get<bool>());
  // Both within the bounds: the deviation is measured on M's true pose.
  for (const RunResult* r : {&a, &c, &exact}) {
    const double d = r->summary["object_diameter"].get<double>();
    EXPECT_LE(r->summary["deviation"]["push"]["max"].get<double>(), 0.02 * d);
    EXPECT_LE(r->summary["final_error"]["position"].get<double>(), 0.01 * d);
  }
}

TEST(Repeat, WritesTheTablesAndTheThesisFiguresForASmallCase) {
  const std::string out = out_dir("repeat_small");
  const std::string cmd = "cd '" + kSource +
                          "' && launch_scripts/repeat.sh --scenario tests/integration/scenarios/corridor_noisy.yaml "
                          "--robots '2 3' --seeds 2 --jobs 1 --domain 73 --out '" +
                          out + "' 2>&1; echo exit=$?";
  const std::string log = shell(cmd);
  ASSERT_NE(log.find("exit=0"), std::string::npos) << log;
  const std::string md = read_file(fs::path(out) / "repeatability.md");
  for (const char* part : {"## Summary (Figures 54 and 55)", "### 2 robots", "### 3 robots", "fig52_push.svg",
                           "thesis: on average push"}) {
    EXPECT_NE(md.find(part), std::string::npos) << part << " missing from\n" << md;
  }
  // One summary row per team, every run completed and within the bounds.
  EXPECT_TRUE(std::regex_search(md, std::regex(R"(\| 2 \| 2 \| 2 \| \d+ \(\d+–\d+\) \|.*\| 2 of 2 \|)"))) << md;
  EXPECT_TRUE(std::regex_search(md, std::regex(R"(\| 3 \| 2 \| 2 \| \d+ \(\d+–\d+\) \|.*\| 2 of 2 \|)"))) << md;
  // One row per run: seeds 1 and 2 of each team, completed.
  EXPECT_EQ(matches(md, R"(\n\| [12] \| yes \| \d+ \|)"), 4) << md;
  // The figures: a bar per run and team (52, 53), three per team (54, 55).
  auto bars = [](const std::string& svg) { return matches(svg, "<rect x=[^>]*><title>"); };
  for (const char* f : {"fig52_push.svg", "fig53_rotate.svg", "fig54_push_summary.svg", "fig55_rotate_summary.svg"}) {
    const std::string svg = read_file(fs::path(out) / f);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u) << f;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << f;
  }
  // Well-formed XML, as a browser reads it.
  const std::string parse = shell("cd '" + out + "' && python3 -c 'import sys, xml.dom.minidom as m; "
                                  "[m.parse(f) for f in sys.argv[1:]]' fig5*.svg 2>&1; echo exit=$?");
  EXPECT_NE(parse.find("exit=0"), std::string::npos) << parse;
  EXPECT_EQ(bars(read_file(fs::path(out) / "fig52_push.svg")), 4);
  EXPECT_EQ(bars(read_file(fs::path(out) / "fig54_push_summary.svg")), 6);
  EXPECT_NE(read_file(fs::path(out) / "fig54_push_summary.svg").find("thesis average"), std::string::npos);

  // Against a baseline (here itself): every team's time-steps at ratio 1.
  const std::string cmp = shell("cd '" + kSource + "' && python3 launch_scripts/repeat_table.py '" + out +
                                "' --baseline '" + out + "' 2>&1; echo exit=$?");
  EXPECT_NE(cmp.find("exit=0"), std::string::npos) << cmp;
  EXPECT_EQ(matches(read_file(fs::path(out) / "repeatability.md"), R"(\| 1\.000 \(seed at most 1\.000\) \|)"), 2);
}

TEST(Repeat, RefusesBadArgumentsWithAReason) {
  const std::string repeat = "cd '" + kSource + "' && launch_scripts/repeat.sh ";
  std::string r = shell(repeat + "--seeds 0 2>&1; echo exit=$?");
  EXPECT_NE(r.find("--seeds must be at least 1"), std::string::npos) << r;
  EXPECT_NE(r.find("exit=2"), std::string::npos) << r;
  r = shell(repeat + "--robots 'three' 2>&1; echo exit=$?");
  EXPECT_NE(r.find("take whole numbers, got 'three'"), std::string::npos) << r;
  EXPECT_NE(r.find("exit=2"), std::string::npos) << r;
  r = shell(repeat + "--scenario /nonexistent.yaml 2>&1; echo exit=$?");
  EXPECT_NE(r.find("/nonexistent.yaml"), std::string::npos) << r;
  EXPECT_NE(r.find("exit=2"), std::string::npos) << r;
}
