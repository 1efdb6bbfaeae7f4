// The pictures and the benchmark's JSON.
#include "team/team_sim/team_plots.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "team/team_sim/claims_timeline.h"
#include "team/team_sim/team_benchmark.h"

namespace naoloop::team_sim {
namespace {

TEST(TeamPlots, DrawsTheFieldWithTheTeam) {
  InProcessConfig c;
  c.world.script = default_script(40.0);
  c.channel.message_budget = -1;
  const InProcessResult r = run_in_process(c);
  ASSERT_TRUE(r.end_of_ready);
  const cv::Mat img = draw_field_snapshot(*r.end_of_ready, c.formation.field, "READY");
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.cols, static_cast<int>(std::lround((9.0 + 1.4) * 80)));
  // Not only grass and lines: robots are drawn.
  cv::Mat grass_or_white;
  cv::inRange(img, cv::Scalar(60, 140, 40), cv::Scalar(60, 140, 40), grass_or_white);
  const int grass = cv::countNonZero(grass_or_white);
  cv::inRange(img, cv::Scalar(255, 255, 255), cv::Scalar(255, 255, 255), grass_or_white);
  const int white = cv::countNonZero(grass_or_white);
  EXPECT_GT(img.rows * img.cols - grass - white, 1000);
  const std::string path = (std::filesystem::temp_directory_path() / "naoloop_team_plot_test.png").string();
  write_png(path, img);
  EXPECT_FALSE(cv::imread(path).empty());
  std::remove(path.c_str());
  EXPECT_THROW(write_png("/nonexistent/dir/x.png", img), std::runtime_error);
}

TEST(TeamBenchmark, ReportsEveryMethodByLossInTheIssuesShape) {
  TeamBenchmarkConfig c;
  c.loss_percent = {0, 50};
  c.seeds = 1;
  c.duration_s = 60.0;
  const TeamBenchmarkResult r = run_team_benchmark(c);
  const nlohmann::json j = benchmark_json(r);
  for (const char* method : {"posts_roles", "auction"}) {
    for (const char* loss : {"0", "50"}) {
      const auto& m = j.at("methods").at(method).at("by_loss").at(loss);
      for (const char* key : {"sync_rate", "flicker_per_min", "cycles_without_leader", "cycles_two_leaders",
                              "cycles_two_keepers", "leader_time_to_ball_s", "budget_used"}) {
        EXPECT_TRUE(m.contains(key)) << method << " " << loss << " " << key;
      }
    }
    EXPECT_DOUBLE_EQ(j["methods"][method]["by_loss"]["0"]["sync_rate"].get<double>(), 1.0);
  }
  // Issue 28's figures for every method, each a mean with its 95 % interval beside it.
  for (const char* method : {"claims", "posts_roles", "auction"}) {
    for (const char* loss : {"0", "50"}) {
      const auto& m = j.at("methods").at(method).at("by_loss").at(loss);
      for (const char* key : {"valid_claims_rate", "one_leader_rate", "cycles_two_leaders",
                              "cycles_no_leader", "longest_two_leader_s", "reconverge_p50_s",
                              "reconverge_p95_s", "view_sync_rate", "leader_view_sync", "cycles_two_keepers",
                              "messages_per_min", "bytes_per_message", "budget_exceeded"}) {
        EXPECT_TRUE(m.contains(key)) << method << " " << loss << " " << key;
        EXPECT_TRUE(m.at("ci95").contains(key)) << method << " " << loss << " " << key;
      }
      EXPECT_EQ(m.at("budget_exceeded").get<double>(), 0.0) << method << " " << loss;
    }
  }
  EXPECT_DOUBLE_EQ(j["methods"]["claims"]["by_loss"]["0"]["view_sync_rate"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["methods"]["claims"]["by_loss"]["0"]["bytes_per_message"].get<double>(), 42.0);
  const cv::Mat plot = draw_sync_vs_loss(r);
  EXPECT_FALSE(plot.empty());

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "naoloop_team_figures_test";
  std::filesystem::create_directories(dir);
  InProcessConfig run;
  run.world.script = default_script(60.0);
  run.channel.message_budget = -1;
  const std::vector<std::string> paths = write_team_figures(dir.string(), run, &r);
  EXPECT_EQ(paths.size(), 3u);
  for (const std::string& p : paths) EXPECT_FALSE(cv::imread(p).empty()) << p;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace naoloop::team_sim

namespace naoloop::team_sim {
namespace {

TEST(ClaimsTimeline, RecordsEveryCycleAndDrawsIt) {
  InProcessConfig run;
  run.method = team::AssignmentMethod::kClaims;
  run.world.script = default_script(100.0);
  run.channel.message_budget = -1;
  const ClaimsTimeline t = record_claims_timeline(run);
  ASSERT_EQ(t.claimed.size(), 1000u);
  ASSERT_EQ(t.state.size(), t.claimed.size());
  int playing_with_one_leader = 0, playing = 0;
  for (std::size_t k = 0; k < t.claimed.size(); ++k) {
    if (t.state[k] != team::GameState::kPlaying) continue;
    ++playing;
    playing_with_one_leader += t.leaders[k] == 1 ? 1 : 0;
  }
  EXPECT_GT(playing, 250);
  EXPECT_GT(playing_with_one_leader, playing - 10);
  const cv::Mat img = draw_claims_timeline(t, "test");
  EXPECT_EQ(img.cols, 1200);
  EXPECT_FALSE(img.empty());
}

}  // namespace
}  // namespace naoloop::team_sim
