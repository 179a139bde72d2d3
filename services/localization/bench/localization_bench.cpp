// SPDX-License-Identifier: Apache-2.0
// Per-frame latency of hrvo-localization for 4, 16 and 64 tags (noise sigma 2, blur 0.8 px):
// - BM_CoreProcessFrame/TAGS/WIDTH/WINDOWS: LocalizationCore::processFrame alone (detect, floor
//   poses, filters) at 1024x768, or 2048x1536 over a scene twice as wide (the lab's HD camera:
//   tags as many pixels across); WINDOWS 1: detection near the tracks and in one band per frame
//   (scan.windows, the default), 0: the whole frame every time.
// - BM_NodeFrameToRobotState: the real LocalizationNode with its DDS source in this process: a
//   CameraFrame is written on DDS (isolated domain 219), and the time is measured by the node
//   from the frame's arrival in the Reader callback to its last RobotState written. Frames are
//   sent one at a time (the next after the previous one's states), so no frame is superseded.
// Both print median and p95 [ms] as counters; the iteration time is the measured latency.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "hrvo/dds/dds.h"
#include "localization_config.h"
#include "localization_node.h"
#include "../test/test_scenes.h"

namespace {

using namespace hrvo::localization;

// test::quantile, 0 for no values.
double quantile(std::vector<double> values, double q) {
  return test::quantile(std::move(values), q).value_or(0.0);
}

// The test scenes' camera, or one of twice the pixels each way over a scene twice as wide.
hrvo::vision::CameraModel benchCamera(int width) {
  if (width == 1024) return test::simulatorCamera();
  return hrvo::vision::CameraModel::overhead(2048, 1536, Eigen::Vector2d(-4.34, -4.34),
                                             Eigen::Vector2d(4.34, 4.34), 3.5);
}

// Pre-rendered frames of `count` robots moving a little from frame to frame.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): robots, frames, then pixels, as named.
std::vector<cv::Mat> renderFrames(int count, int frames, int width = 1024) {
  hrvo::vision::FrameStyle style;
  style.noise_sigma = 2.0;
  style.blur_sigma = 0.8;
  hrvo::vision::FrameRenderer renderer(benchCamera(width), style);
  std::vector<cv::Mat> out;
  auto robots = test::gridScene(count, 1);
  const double scale = width / 1024.0;
  for (auto& robot : robots) {
    robot.x *= scale;
    robot.y *= scale;
  }
  for (int k = 0; k < frames; ++k) {
    for (auto& robot : robots) robot.x += 0.25 / 15.0 * (k % 2 == 0 ? 1.0 : -1.0);
    cv::Mat frame;
    renderer.render(robots, frame);
    out.push_back(frame);
  }
  return out;
}

void report(benchmark::State& state, const std::vector<double>& latencies, int tags_found) {
  state.counters["median_ms"] = 1e3 * quantile(latencies, 0.5);
  state.counters["p95_ms"] = 1e3 * quantile(latencies, 0.95);
  state.counters["tags_per_frame"] = tags_found;
}

void BM_CoreProcessFrame(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const int width = static_cast<int>(state.range(1));
  const auto frames = renderFrames(count, 16, width);
  LocalizationConfig config = test::configWithTags(count);
  config.camera = test::cameraConfigOf(benchCamera(width));
  config.scan.windows = state.range(2) != 0;
  LocalizationCore core(config);
  std::vector<double> latencies;
  hrvo::WallTime t = hrvo::wallTimeAt(1.7e9);
  std::size_t k = 0;
  int used = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const FrameResult result = core.processFrame(test::viewOf(frames[k++ % frames.size()]), t += hrvo::fromSeconds(1.0 / 15.0));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    benchmark::DoNotOptimize(result.states.data());
    used = result.used;
    latencies.push_back(seconds);
    state.SetIterationTime(seconds);
  }
  report(state, latencies, used);
}
BENCHMARK(BM_CoreProcessFrame)
    ->ArgsProduct({{4, 16, 64}, {1024, 2048}, {0, 1}})
    ->UseManualTime()
    ->Iterations(200)
    ->Unit(benchmark::kMillisecond);

void BM_NodeFrameToRobotState(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const auto frames = renderFrames(count, 16);
  LocalizationSettings settings;
  settings.core = test::configWithTags(count);
  settings.dds = hrvo::dds::ParticipantConfig{HRVO_DDS_QOS_FILE, "hrvo_default", 219};
  settings.instance = "localization_bench";

  std::mutex mutex;
  std::condition_variable done_cv;
  int done = 0;
  double last_latency = 0.0;
  int used = 0;
  LocalizationNode node(settings, [&](double latency, const FrameResult& result) {
    {
      const std::lock_guard lock(mutex);
      ++done;
      last_latency = latency;
      used = result.used;
    }
    done_cv.notify_all();
  });
  std::atomic<bool> stop{false};
  std::thread runner([&] { node.run(stop); });

  hrvo::dds::ParticipantConfig camera = settings.dds;
  camera.largest_sample_bytes = 1024 * 768 + 4096;  // a camera's segment, sized for its frames
  hrvo::dds::Participant participant(camera, "camera_bench");
  hrvo::dds::Writer<hrvo_msgs::msg::CameraFrame> writer(participant);
  if (!writer.waitForMatch(1, std::chrono::seconds(20))) {
    state.SkipWithError("the node's frame reader did not match");
  }
  hrvo_msgs::msg::CameraFrame sample;
  sample.camera_id(0);
  sample.width(1024);
  sample.height(768);
  sample.step(1024);
  sample.encoding("mono8");
  std::vector<double> latencies;
  std::uint32_t sequence = 0;
  for (auto _ : state) {
    const cv::Mat& frame = frames[sequence % frames.size()];
    sample.data(std::vector<std::uint8_t>(frame.data, frame.data + frame.total()));
    sample.sequence_number(++sequence);
    sample.capture_stamp(hrvo::dds::nowStamp());
    int before = 0;
    {
      const std::lock_guard lock(mutex);
      before = done;
    }
    writer.write(sample);
    std::unique_lock lock(mutex);
    if (!done_cv.wait_for(lock, std::chrono::seconds(5), [&] { return done > before; })) {
      state.SkipWithError("no RobotStates for a frame within 5 s");
      break;
    }
    latencies.push_back(last_latency);
    state.SetIterationTime(last_latency);
  }
  report(state, latencies, used);
  stop.store(true);
  runner.join();
}
BENCHMARK(BM_NodeFrameToRobotState)->Arg(4)->Arg(16)->Arg(64)->UseManualTime()->Iterations(200)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
