// SPDX-License-Identifier: Apache-2.0
// Render time per simulated camera frame (tag36h11 at 4x supersampling, blur 0.8 px, noise
// sigma 2) for 4, 16 and 64 robots, and the tuned detector on the same frames: at 1024x768, and
// at 2048x1536 over a scene twice as wide (the lab's HD camera, config/simulator/lab_hd.yaml),
// so that the tags are as many pixels across in both.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "hrvo/vision/frame_renderer.h"
#include "hrvo/vision/tag_detector.h"

namespace {

using hrvo::vision::CameraModel;
using hrvo::vision::FrameRenderer;
using hrvo::vision::RobotAppearance;

// n robots on a square grid `pitch` apart (0.42 m: discs 8 cm apart), all inside an overhead
// camera's view that keeps the tags ~29 px across as in the lab.
// NOLINTNEXTLINE(bugprone-easily-swappable-parameters): a count, then a spacing in m.
std::vector<RobotAppearance> grid(int n, double pitch) {
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  std::vector<RobotAppearance> robots;
  for (int i = 0; i < n; ++i) {
    RobotAppearance robot;
    robot.tag_id = i;
    robot.x = pitch * (i % side - 0.5 * (side - 1));
    // NOLINTNEXTLINE(bugprone-integer-division): i / side is the row, on purpose.
    robot.y = pitch * (i / side - 0.5 * (side - 1));
    robot.heading = 0.37 * i;
    robots.push_back(robot);
  }
  return robots;
}

// Arguments: robots, image width (the height is 3/4 of it); wider images see a wider scene.
struct Scene {
  CameraModel camera;
  std::vector<RobotAppearance> robots;
};

Scene sceneFor(const benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int width = static_cast<int>(state.range(1));
  const double scale = width / 1024.0;
  const double pitch = 0.42 * scale;
  const double half = scale * (0.21 * std::ceil(std::sqrt(n)) + 0.3);
  return {CameraModel::overhead(width, width * 3 / 4, Eigen::Vector2d(-half, -half),
                                Eigen::Vector2d(half, half), 3.5),
          grid(n, pitch)};
}

void sizes(benchmark::internal::Benchmark* bench) {
  for (const int width : {1024, 2048}) {
    for (const int robots : {4, 16, 64}) bench->Args({robots, width});
  }
}

void BM_RenderFrame(benchmark::State& state) {
  const Scene scene = sceneFor(state);
  FrameRenderer renderer(scene.camera);
  cv::Mat frame;
  for (auto _ : state) {
    renderer.render(scene.robots, frame);
    benchmark::DoNotOptimize(frame.data);
  }
  state.counters["robots"] = static_cast<double>(scene.robots.size());
}
BENCHMARK(BM_RenderFrame)->Apply(sizes)->Unit(benchmark::kMillisecond);

void BM_DetectFrame(benchmark::State& state) {
  const Scene scene = sceneFor(state);
  FrameRenderer renderer(scene.camera);
  cv::Mat frame;
  renderer.render(scene.robots, frame);
  hrvo::vision::TagDetector detector;
  std::size_t found = 0;
  for (auto _ : state) {
    found = detector.detect(frame).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["robots"] = static_cast<double>(scene.robots.size());
  state.counters["detected"] = static_cast<double>(found);
}
BENCHMARK(BM_DetectFrame)->Apply(sizes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
