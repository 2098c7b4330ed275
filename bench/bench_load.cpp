// Sequence loading throughput: the published `gears` sequence (when ../shared/data is there)
// and a generated 250-frame, ~10k-vertex sequence written by this program, plain and with
// texture coordinates and normals per corner. Each load is
// measured next to the time to merely read the same bytes (the I/O floor), and the ratio is
// printed at the end.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>

#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/mesh_file.h"
#include "pipeline/formats/obj_format.h"
#include "pipeline/formats/sequence_loader.h"

namespace fs = std::filesystem;

namespace {

constexpr int kGeneratedFrames = 250;
constexpr int kSubdivisions = 5;  // icosphere: 10242 vertices, 20480 triangles
constexpr int kGeneratedCenters = 1000;

struct Dataset {
  std::string name;
  fs::path folder;
  std::vector<fs::path> files;  // every file the loader reads
  size_t bytes = 0;
  int frames = 0;
};

// Seconds per iteration (wall and process CPU) as measured by the benchmarks, for the summary.
struct Timing {
  double wall = 0;
  double cpu = 0;
};
std::map<std::string, Timing> timings;

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

tvm::Mesh icosphere(int subdivisions) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<Eigen::Vector3f> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v)
    p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoints;
    const auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      v.push_back((v[a] + v[b]).normalized());
      return midpoints[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& tri : f) {
      const int ab = midpoint(tri[0], tri[1]);
      const int bc = midpoint(tri[1], tri[2]);
      const int ca = midpoint(tri[2], tri[0]);
      next.insert(next.end(), {{tri[0], ab, ca}, {tri[1], bc, ab}, {tri[2], ca, bc}, {ab, bc, ca}});
    }
    f.swap(next);
  }
  tvm::Mesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i)
    mesh.vertices.row(static_cast<Eigen::Index>(i)) = v[i];
  mesh.triangles.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i)
    mesh.triangles.row(static_cast<Eigen::Index>(i)) = f[i];
  return mesh;
}

// The sphere's surface attributes as a textured capture has them: a texture coordinate and a
// normal per vertex (spherical mapping), the corners' indices, a material and a group.
std::shared_ptr<const tvm::SurfaceAttributes> sphereAttributes(const tvm::Mesh& sphere) {
  auto a = std::make_shared<tvm::SurfaceAttributes>();
  a->comments = {" a textured sphere"};
  a->materialLibraries = {"sphere.mtl"};
  a->statements = {{tvm::FaceStatement::Kind::Group, 0, "sphere"},
                   {tvm::FaceStatement::Kind::Material, 0, "skin"}};
  a->normals = sphere.vertices.rowwise().normalized();
  a->normalCorners = sphere.triangles;
  a->texCoords.resize(sphere.vertices.rows(), 2);
  for (Eigen::Index i = 0; i < sphere.vertices.rows(); ++i) {
    const Eigen::RowVector3f n = a->normals.row(i);
    a->texCoords.row(i) << 0.5f + std::atan2(n.z(), n.x()) / (2.0f * float(M_PI)),
        0.5f + std::asin(std::clamp(n.y(), -1.0f, 1.0f)) / float(M_PI);
  }
  a->texCorners = sphere.triangles;
  return a;
}

// A breathing, wobbling sphere with per-frame noise, in the published layout with centers;
// `textured`: with texture coordinates, normals and a material in every OBJ.
void generate(const fs::path& folder, bool textured) {
  const tvm::Mesh sphere = icosphere(kSubdivisions);
  const auto attributes = textured ? sphereAttributes(sphere) : nullptr;
  fs::create_directories(folder / "meshes");
  fs::create_directories(folder / "centers");
  tbb::parallel_for(0, kGeneratedFrames, [&](int frame) {
    std::mt19937 rng(static_cast<unsigned>(frame) + 1);
    std::normal_distribution<float> noise(0.0f, 0.002f);
    tvm::Mesh mesh = sphere;
    const float phase = 2.0f * static_cast<float>(M_PI) * frame / kGeneratedFrames;
    for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
      auto p = mesh.vertices.row(i);
      const float wobble = 1.0f + 0.1f * std::sin(3.0f * p.y() + phase);
      p *= wobble;
      p += Eigen::RowVector3f(noise(rng), noise(rng), noise(rng));
    }
    char name[64];
    std::snprintf(name, sizeof name, "mesh_%04d.obj", frame);
    tvm::writeObj(folder / "meshes" / name, mesh.vertices, mesh.triangles, attributes.get());
    std::snprintf(name, sizeof name, "mesh_%04d.bin", frame);
    tvm::writeCenters(folder / "centers" / name, mesh.vertices.topRows(kGeneratedCenters) * 0.5f);
  });
}

Dataset describe(const std::string& name, const fs::path& folder) {
  Dataset d;
  d.name = name;
  d.folder = folder;
  for (const char* sub : {"meshes", "centers"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder / sub, ec)) {
      d.files.push_back(e.path());
      d.bytes += fs::file_size(e.path());
      if (tvm::isMeshFile(e.path())) ++d.frames;
    }
  }
  return d;
}

void loadBenchmark(benchmark::State& state, const Dataset* d) {
  double wall = 0;
  double cpu = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    tvm::Sequence seq = tvm::loadSequence(d->folder);
    benchmark::DoNotOptimize(seq.frames.data());
    cpu += cpuSeconds() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (seq.frameCount() != d->frames) state.SkipWithError("wrong frame count");
  }
  const double n = static_cast<double>(state.iterations());
  timings["load " + d->name] = {wall / n, cpu / n};
  state.SetBytesProcessed(static_cast<int64_t>(d->bytes) * state.iterations());
  state.counters["MB/s"] =
      benchmark::Counter(d->bytes / 1e6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["frames/s"] =
      benchmark::Counter(d->frames, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB/cpu-s"] = benchmark::Counter(d->bytes / 1e6 * n / std::max(cpu, 1e-9));
}

// The I/O floor: the same files read into memory, in parallel like the loader.
void readBenchmark(benchmark::State& state, const Dataset* d) {
  double wall = 0;
  double cpu = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    std::vector<size_t> sums(d->files.size());
    // Read like the loader reads (one buffer per thread, reused), nothing parsed.
    tbb::parallel_for(size_t{0}, d->files.size(),
                      [&](size_t i) { sums[i] = tvm::readFileReused(d->files[i]).size(); });
    benchmark::DoNotOptimize(sums.data());
    cpu += cpuSeconds() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double n = static_cast<double>(state.iterations());
  timings["read " + d->name] = {wall / n, cpu / n};
  state.SetBytesProcessed(static_cast<int64_t>(d->bytes) * state.iterations());
  state.counters["MB/s"] =
      benchmark::Counter(d->bytes / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

void summary(const std::vector<Dataset>& datasets) {
  std::printf("\nSequence loading (%u hardware threads):\n", std::thread::hardware_concurrency());
  for (const Dataset& d : datasets) {
    const auto load = timings.find("load " + d.name);
    const auto read = timings.find("read " + d.name);
    if (load == timings.end() || read == timings.end()) continue;
    const double mb = d.bytes / 1e6;
    std::printf(
        "  %-10s %3d frames, %6.1f MB: load %.3f s = %6.1f MB/s, %6.1f frames/s "
        "(%.0f MB per CPU-second); read only %.3f s = %6.1f MB/s; load/read = %.1fx\n",
        d.name.c_str(), d.frames, mb, load->second.wall, mb / load->second.wall,
        d.frames / load->second.wall, mb / std::max(load->second.cpu, 1e-9), read->second.wall,
        mb / read->second.wall, load->second.wall / read->second.wall);
  }
  std::printf("  target: gears (88 MB) in <= 1.5 s on 2 cores; >= 150 MB/s per core parsing\n");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  std::vector<Dataset> datasets;
  datasets.reserve(3);
  const fs::path gears = fs::path(TVM_SHARED_DATA) / "gears";
  if (fs::is_directory(gears / "meshes"))
    datasets.push_back(describe("gears", gears));
  else
    std::printf("note: %s not found, skipping the gears benchmarks\n", gears.c_str());

  const fs::path scratch =
      fs::temp_directory_path() / ("tvm-bench-load-" + std::to_string(::getpid()));
  std::printf("generating %d frames of a %d-times subdivided sphere in %s ...\n", kGeneratedFrames,
              kSubdivisions, scratch.c_str());
  std::fflush(stdout);
  generate(scratch / "sphere", false);
  datasets.push_back(describe("sphere250", scratch / "sphere"));
  // The same frames with texture coordinates, normals and their corners (files ~2.4× larger).
  generate(scratch / "textured", true);
  datasets.push_back(describe("textured", scratch / "textured"));

  for (const Dataset& d : datasets) {
    benchmark::RegisterBenchmark(("load/" + d.name).c_str(), loadBenchmark, &d)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("read_only/" + d.name).c_str(), readBenchmark, &d)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3)
        ->UseRealTime();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  summary(datasets);

  std::error_code ec;
  fs::remove_all(scratch, ec);
  return 0;
}
