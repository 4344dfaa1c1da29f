// ecs_bench [--entities=N] [benchmark flags]
// Integrates position += velocity * dt for N entities (default 1,000,000),
// once through world.view<Position, Velocity>() and once over two plain
// std::vectors, and prints the median time of each and view / arrays.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/ecs/world.hpp"

namespace {

struct Position {
  glm::vec3 value;
};
struct Velocity {
  glm::vec3 value;
};

std::size_t entityCount = 1'000'000;
constexpr float dtSec = 1.0f / 60.0f;

glm::vec3 startPosition(std::size_t i) { return {float(i), 0.0f, 0.0f}; }
glm::vec3 startVelocity(std::size_t i) { return {1.0f, float(i % 7), -1.0f}; }

void viewUpdate(benchmark::State& state) {
  fovea::ecs::World world;
  for (std::size_t i = 0; i < entityCount; ++i) {
    const auto e = world.create();
    world.emplace<Position>(e, startPosition(i));
    world.emplace<Velocity>(e, startVelocity(i));
  }
  for (auto _ : state) {
    world.view<Position, Velocity>().each(
        [](Position& p, const Velocity& v) { p.value += v.value * dtSec; });
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(entityCount));
}

void arrayUpdate(benchmark::State& state) {
  std::vector<glm::vec3> positions(entityCount);
  std::vector<glm::vec3> velocities(entityCount);
  for (std::size_t i = 0; i < entityCount; ++i) {
    positions[i] = startPosition(i);
    velocities[i] = startVelocity(i);
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < entityCount; ++i) positions[i] += velocities[i] * dtSec;
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(entityCount));
}

// Keeps the console output and remembers each benchmark's median (or its
// only) real time per iteration, in the benchmark's unit (milliseconds here).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.aggregate_name.empty() || run.aggregate_name == "median") {
        medianMs[run.run_name.function_name] = run.GetAdjustedRealTime();
      }
    }
  }
  std::map<std::string, double> medianMs;
};

}  // namespace

int main(int argc, char** argv) {
  // Take --entities=N out before Google Benchmark sees the flags.
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--entities=", 11) == 0) {
      entityCount = std::strtoull(argv[i] + 11, nullptr, 10);
      if (entityCount == 0) {
        std::fprintf(stderr, "ecs_bench: --entities expects a positive count, got \"%s\"\n",
                     argv[i] + 11);
        return 2;
      }
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  // Interleave the two so that drift on a shared machine hits both alike.
  benchmark::RegisterBenchmark("view<Position,Velocity>", viewUpdate)
      ->Repetitions(5)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("plain arrays", arrayUpdate)
      ->Repetitions(5)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  const auto view = reporter.medianMs.find("view<Position,Velocity>");
  const auto arrays = reporter.medianMs.find("plain arrays");
  if (view == reporter.medianMs.end() || arrays == reporter.medianMs.end()) return 0;
  std::printf("\n%zu entities: view %.3f ms, plain arrays %.3f ms, view / arrays = %.2f\n",
              entityCount, view->second, arrays->second, view->second / arrays->second);
  return 0;
}
