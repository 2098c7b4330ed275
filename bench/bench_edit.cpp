// The editing engine at the published sizes, on generated humanoids with ground-truth
// centers: 175 frames × ~10k vertices × 1000 centers and 250 × ~10k × 4000. Measured: building
// every surface binding, one full-sequence commit (spread + carry + surface, all frames), a
// one-frame preview, and — in the same run — a straightforward implementation of the
// published surface step (per edit and frame: a k-d tree over the centers, k-NN of every
// vertex, eq. 4.3), with the ratio printed at the end, and the session's memory.
#include <benchmark/benchmark.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/edit/center_grid.h"
#include "pipeline/edit/edit_session.h"
#include "pipeline/edit/frame_binding.h"
#include "pipeline/geometry/point_index.h"
#include "synth/humanoid_generator.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Size {
  int frames, vertices, centers;
  std::string name() const {
    return std::to_string(frames) + "x" + std::to_string(vertices / 1000) + "k/" +
           std::to_string(centers);
  }
};

struct Fixture {
  tvm::Sequence sequence;
  std::unique_ptr<tvm::EditSession> session;
  tvm::Stroke stroke;
  long long vertices = 0;
  double rssBeforeSession = 0, rssAfterCommit = 0;  // MiB
};

// Resident and peak resident memory of this process, in MiB.
double statusMiB(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(line.find(':') + 1)) / 1024.0;
  return 0;
}

// Process CPU seconds (all threads): wall time is unreliable on a machine shared with builds.
double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// CPU seconds the kernel spent for this process (page faults, mostly).
double kernelSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_stime.tv_usec);
}

std::map<std::string, std::vector<double>> samples;  // seconds per iteration, by benchmark

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Fixture& fixture(const Size& size) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[size.name()];
  if (slot) return *slot;
  slot = std::make_unique<Fixture>();
  Fixture& f = *slot;
  tvm::synth::SynthOptions o;
  o.clip = tvm::synth::Clip::Walk;
  o.frames = size.frames;
  o.vertices = size.vertices;
  o.centers = size.centers;
  const auto start = Clock::now();
  tvm::synth::SynthSample sample = tvm::synth::synthesize(o);
  f.sequence.name = "humanoid";
  f.sequence.frames.resize(size.frames);
  for (int i = 0; i < size.frames; ++i) {
    f.sequence.frames[i].vertices = std::move(sample.meshes[i].vertices);
    f.sequence.frames[i].triangles = std::move(sample.meshes[i].triangles);
    f.sequence.frames[i].centers.emplace(std::move(sample.centers[i]));
    f.vertices += f.sequence.frames[i].vertices.rows();
  }
  std::fprintf(stderr, "generated %s (%lld vertices in all) in %.1f s\n", size.name().c_str(),
               f.vertices, std::chrono::duration<double>(Clock::now() - start).count());
  f.rssBeforeSession = statusMiB("VmRSS");
  f.session = std::make_unique<tvm::EditSession>(f.sequence);
  const double spacing = f.session->trajectoryAffinity().spacing();
  f.stroke.frame = size.frames / 2;
  f.stroke.operation = tvm::TranslateCenter{size.centers / 3, Eigen::Vector3f(0.03f, 0.02f, 0)};
  f.stroke.brush.falloff = tvm::Falloff::gaussianRadius(3 * spacing);
  return f;
}

void manual(benchmark::State& state, const std::string& key, double seconds) {
  state.SetIterationTime(seconds);
  samples[key].push_back(seconds);
}

void BM_BindAll(benchmark::State& state, Size size) {
  Fixture& f = fixture(size);
  for (auto _ : state) {
    tvm::EditSession fresh(f.sequence);
    const auto start = Clock::now();
    const double cpu = cpuSeconds();
    fresh.bindAll();
    samples["bind cpu " + size.name()].push_back(cpuSeconds() - cpu);
    manual(state, "bind " + size.name(),
           std::chrono::duration<double>(Clock::now() - start).count());
  }
}

void BM_Commit(benchmark::State& state, Size size) {
  Fixture& f = fixture(size);
  f.session->bindAll();
  for (auto _ : state) {
    const auto start = Clock::now();
    const double cpu = cpuSeconds();
    const tvm::EditStep step = f.session->commit(f.stroke);
    samples["commit cpu " + size.name()].push_back(cpuSeconds() - cpu);
    manual(state, "commit " + size.name(),
           std::chrono::duration<double>(Clock::now() - start).count());
    f.session->apply(step, false);  // undo
  }
  // Memory with one step kept for undo, as a document keeps it.
  const tvm::EditStep kept = f.session->commit(f.stroke);
  f.rssAfterCommit = statusMiB("VmRSS");
  f.session->apply(kept, false);
}

// The same commit on a session that bound nothing yet (the first edit after opening, or a
// sequence too large to bind ahead): every frame is scanned, nothing laid out.
void BM_CommitCold(benchmark::State& state, Size size) {
  Fixture& f = fixture(size);
  for (auto _ : state) {
    tvm::EditSession fresh(f.sequence);
    const auto start = Clock::now();
    const double cpu = cpuSeconds();
    fresh.commit(f.stroke);
    samples["cold commit cpu " + size.name()].push_back(cpuSeconds() - cpu);
    manual(state, "cold commit " + size.name(),
           std::chrono::duration<double>(Clock::now() - start).count());
  }
}

void BM_Preview(benchmark::State& state, Size size) {
  Fixture& f = fixture(size);
  f.session->bindAll();
  for (auto _ : state) {
    const auto start = Clock::now();
    benchmark::DoNotOptimize(f.session->preview(f.stroke.frame, f.stroke));
    manual(state, "preview " + size.name(),
           std::chrono::duration<double>(Clock::now() - start).count());
  }
}

// The published surface step, written straightforwardly: per frame a k-d tree over the
// unedited centers, the k = 8 nearest of every vertex, w_i = 1 − d_i/d_k normalised (eq. 4.3),
// v̂ = v + Σ w̄_i (ĉ_i − c_i). Frames in parallel, like the engine.
void BM_PublishedSurfaceStep(benchmark::State& state, Size size) {
  Fixture& f = fixture(size);
  const tvm::EditStep step = f.session->commit(f.stroke);  // the edited centers ĉ to deform with
  const int k = 8;
  for (auto _ : state) {
    const auto start = Clock::now();
    const double cpu = cpuSeconds();
    tbb::parallel_for(0, size.frames, [&](int g) {
      const tvm::Frame& frame = f.sequence.frames[g];
      const tvm::Points& c = *frame.centers;
      const tvm::Points edited = f.session->centers(g);
      const tvm::PointIndex tree(c);
      tvm::Points out(frame.vertices.rows(), 3);
      int32_t ids[k];
      float d2[k];
      for (Eigen::Index v = 0; v < frame.vertices.rows(); ++v) {
        const int n = tree.nearest(frame.vertices.row(v).data(), k, ids, d2);
        const float dk = std::sqrt(d2[n - 1]);
        float w[k], total = 0;
        for (int i = 0; i < n; ++i)
          total += w[i] = 1.0f - std::sqrt(d2[i]) / dk;
        Eigen::RowVector3f p = frame.vertices.row(v);
        if (total > 0)
          for (int i = 0; i < n; ++i)
            p += (w[i] / total) * (edited.row(ids[i]) - c.row(ids[i]));
        out.row(v) = p;
      }
      benchmark::DoNotOptimize(out.data());
    });
    samples["published cpu " + size.name()].push_back(cpuSeconds() - cpu);
    manual(state, "published " + size.name(),
           std::chrono::duration<double>(Clock::now() - start).count());
  }
  f.session->apply(step, false);
}

const Size kSizes[] = {{175, 10000, 1000}, {250, 10000, 4000}};

// Seconds per GiB to fault in fresh memory, all threads together: on a virtual machine a
// first touch costs the hypervisor far more than the zeroing, and it does not scale with
// threads, so it bounds any design that stores what an edit changed.
double faultSecondsPerGiB() {
  const size_t bytes = size_t{256} << 20;
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto start = Clock::now();
  tbb::parallel_for(0, threads, [&](int) {
    void* p =
        mmap(nullptr, bytes / threads, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return;
    for (size_t i = 0; i < bytes / threads; i += 4096)
      static_cast<volatile char*>(p)[i] = 1;
    munmap(p, bytes / threads);
  });
  return std::chrono::duration<double>(Clock::now() - start).count() * 4.0;
}

// CPU seconds per vertex of this engine's exact binding (k nearest centers and weights, the
// candidate-list search of tile_nearest.h), on one thread over a whole frame whose every
// center moved: the scan an edit makes of a frame without a cached binding, nothing stored.
double bindSecondsPerVertex(const tvm::Frame& frame) {
  double seconds = 0;
  tbb::task_arena one(1);
  one.execute([&] {
    const tvm::FrameBinding binding(frame.vertices, *frame.centers, {});
    const std::vector<char> moved(frame.centers->rows(), 1);
    std::vector<int32_t> all(frame.centers->rows());
    std::iota(all.begin(), all.end(), 0);
    long long visited = 0;
    const double start = cpuSeconds();
    binding.forEachTouched(moved, all,
                           [&](int32_t, std::span<const int32_t> c, std::span<const float>) {
                             visited += static_cast<long long>(c.size());
                           });
    seconds = (cpuSeconds() - start) / static_cast<double>(frame.vertices.rows());
    benchmark::DoNotOptimize(visited);
  });
  return seconds;
}

// What any exact design must do for this edit, measured on this machine: bind every vertex
// the edit moves (k nearest centers, weights; at this engine's rate), on all cores, and store
// each new position (12 bytes + a 4-byte index) in fresh memory. Carry, spread, deformation
// and any cached binding come on top, so the commit cannot be faster than this here.
void printScaleFloor(const tvm::EditSession& session) {
  long long moved = 0;
  tbb::enumerable_thread_specific<long long> counts(0);
  tbb::parallel_for(0, session.frameCount(), [&](int f) {
    if (!session.edited(f)) return;
    const tvm::Points now = session.vertices(f);
    const tvm::Points& before = session.original().frames[f].vertices;
    long long n = 0;
    for (Eigen::Index v = 0; v < now.rows(); ++v)
      n += (now.row(v).array() != before.row(v).array()).any() ? 1 : 0;
    counts.local() += n;
  });
  for (long long n : counts)
    moved += n;
  long long all = 0;
  for (const tvm::Frame& f : session.original().frames)
    all += f.vertices.rows();
  const double perVertex =
      bindSecondsPerVertex(session.original().frames[session.frameCount() / 2]);
  const double perGiB = faultSecondsPerGiB();
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  const double bind = static_cast<double>(moved) * perVertex / threads;
  const double store = static_cast<double>(moved) * 16.0 / (1 << 30) * perGiB;
  std::printf(
      "scale floor: the edit moves %lld vertices (%.1f %% of all); binding them costs %.3f "
      "us/vertex on one thread (%u threads: %.2f s), storing their positions %.0f MiB of fresh "
      "memory at %.2f s/GiB (%.2f s): at this binding rate no exact design commits it in less than "
      "%.2f s here\n",
      moved, 100.0 * static_cast<double>(moved) / static_cast<double>(std::max(1LL, all)),
      perVertex * 1e6, threads, bind, static_cast<double>(moved) * 16.0 / (1 << 20), perGiB, store,
      bind + store);
}

// The scale check (issue: 1000 frames × 100k vertices loads, binds and commits an edit in
// ≤ 2 s), only when TVM_BENCH_EDIT_SCALE="frames,vertices,centers[,distinct]" is set (it
// needs several GiB). To keep generation in minutes, `distinct` frames (default 50) are
// generated and repeated to make up the sequence: every frame is still its own copy in
// memory and bound on its own. Timed together: creating the session on the sequence (moved
// in, not copied) and one commit, which scans each frame and binds only the vertices the
// centers it moved may reach.
// TVM_BENCH_EDIT_SCALE_RADIUS sets the brush radius in mean center spacings (default 3).
void BM_Scale(benchmark::State& state, Size size, int distinct, double radiusSpacings) {
  for (auto _ : state) {
    const auto generateStart = Clock::now();
    tvm::synth::SynthOptions o;
    o.clip = tvm::synth::Clip::Walk;
    o.frames = std::min(distinct, size.frames);
    o.vertices = size.vertices;
    o.centers = size.centers;
    tvm::synth::SynthSample sample = tvm::synth::synthesize(o);
    tvm::Sequence seq;
    seq.frames.resize(size.frames);
    for (int i = 0; i < size.frames; ++i) {
      const int from = i % o.frames;
      seq.frames[i].vertices = sample.meshes[from].vertices;
      seq.frames[i].triangles = sample.meshes[from].triangles;
      seq.frames[i].centers.emplace(sample.centers[from]);
    }
    sample = {};
    long long vertices = 0;
    for (const tvm::Frame& f : seq.frames)
      vertices += f.vertices.rows();
    const double generated = std::chrono::duration<double>(Clock::now() - generateStart).count();
    // The brush radius from the edited frame's spacing (a user's choice, not timed).
    const int frame = size.frames / 2;
    const tvm::Points& c = *seq.frames[frame].centers;
    const tvm::CenterGrid grid(c);
    double spacing = 0;
    for (Eigen::Index i = 0; i < c.rows(); ++i) {
      int32_t ids[2];
      float d2[2];
      grid.nearest(c.row(i).data(), 2, ids, d2);
      spacing += std::sqrt(d2[1]) / static_cast<double>(c.rows());
    }
    const double rssBefore = statusMiB("VmRSS");

    const auto start = Clock::now();
    const double cpuStart = cpuSeconds(), kernelStart = kernelSeconds();
    tvm::EditSession session(std::move(seq));
    const double created = std::chrono::duration<double>(Clock::now() - start).count();
    tvm::Stroke stroke;
    stroke.frame = frame;
    stroke.operation = tvm::TranslateCenter{size.centers / 3, Eigen::Vector3f(0.03f, 0.02f, 0)};
    stroke.brush.falloff = tvm::Falloff::gaussianRadius(radiusSpacings * spacing);
    session.commit(stroke);
    manual(state, "scale", std::chrono::duration<double>(Clock::now() - start).count());
    const double cpu = cpuSeconds() - cpuStart, kernel = kernelSeconds() - kernelStart;
    const tvm::CommitTimings& t = session.lastCommitTimings();
    std::printf(
        "scale %s (%d distinct frames, %lld vertices, generated in %.0f s; brush radius %.1f "
        "center spacings): session %.2f s + "
        "commit %.2f s (carry %.3f, spread %.3f, bind + surface %.3f) = %.2f s wall, "
        "%.1f CPU-s of which %.1f in the kernel (target <= 2 s); session state %.0f MiB, RSS "
        "growth %.0f MiB, peak RSS "
        "%.0f MiB\n",
        size.name().c_str(), o.frames, vertices, generated, radiusSpacings, created, t.total(),
        t.carry, t.spread, t.surface, samples["scale"].back(), cpu, kernel,
        static_cast<double>(session.memoryBytes()) / (1 << 20), statusMiB("VmRSS") - rssBefore,
        statusMiB("VmHWM"));
    printScaleFloor(session);
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const Size& s : kSizes) {
    benchmark::RegisterBenchmark(("BindAll/" + s.name()).c_str(), BM_BindAll, s)
        ->Iterations(3)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Commit/" + s.name()).c_str(), BM_Commit, s)
        ->Iterations(15)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("CommitCold/" + s.name()).c_str(), BM_CommitCold, s)
        ->Iterations(5)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Preview/" + s.name()).c_str(), BM_Preview, s)
        ->Iterations(50)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("PublishedSurfaceStep/" + s.name()).c_str(),
                                 BM_PublishedSurfaceStep, s)
        ->Iterations(3)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  }
  if (const char* scale = std::getenv("TVM_BENCH_EDIT_SCALE")) {
    // The brush radius in mean center spacings (3, the editor's default, unless set).
    const char* radius = std::getenv("TVM_BENCH_EDIT_SCALE_RADIUS");
    const double radiusSpacings = radius ? std::atof(radius) : 3.0;
    Size s{};
    int distinct = 50;
    if (std::sscanf(scale, "%d,%d,%d,%d", &s.frames, &s.vertices, &s.centers, &distinct) >= 3)
      benchmark::RegisterBenchmark(("Scale/" + s.name()).c_str(), BM_Scale, s, distinct,
                                   radiusSpacings)
          ->Iterations(1)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  std::printf(
      "\nmedians (targets at 250x10k/4000: commit <= 50 ms, preview <= 2 ms, bind <= 1 s); wall "
      "time, and in [] the process CPU seconds (all threads; / 2 is the wall time on an idle "
      "2-core machine)\n");
  for (const Size& s : kSizes) {
    const std::string n = s.name();
    if (!samples.count("commit " + n) && !samples.count("bind " + n)) continue;
    const double commit = median(samples["commit " + n]);
    const double published = median(samples["published " + n]);
    Fixture& f = fixture(s);
    std::printf(
        "%-12s bind %7.1f ms [%5.2f s]  commit %6.1f ms [%5.3f s] (unbound session %6.1f ms [%5.3f "
        "s])  "
        "preview %6.3f ms  published "
        "surface step %8.1f ms [%5.2f s]  ratio commit %6.1fx, bind %4.2fx (CPU)  session %6.0f "
        "MiB (own state %6.0f MiB)  peak RSS %6.0f MiB\n",
        n.c_str(), 1e3 * median(samples["bind " + n]), median(samples["bind cpu " + n]),
        1e3 * commit, median(samples["commit cpu " + n]), 1e3 * median(samples["cold commit " + n]),
        median(samples["cold commit cpu " + n]), 1e3 * median(samples["preview " + n]),
        1e3 * published, median(samples["published cpu " + n]),
        commit > 0 ? published / commit : 0.0,
        median(samples["bind cpu " + n]) > 0
            ? median(samples["published cpu " + n]) / median(samples["bind cpu " + n])
            : 0.0,
        f.rssAfterCommit - f.rssBeforeSession,
        static_cast<double>(f.session->memoryBytes()) / (1 << 20), statusMiB("VmHWM"));
  }
  return 0;
}
