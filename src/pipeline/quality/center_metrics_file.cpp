#include "pipeline/quality/center_metrics_file.h"

#include <bit>
#include <cstring>
#include <system_error>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/byte_buffer.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/model/content_hash.h"

namespace tvm {

namespace {

constexpr std::string_view kMagic = "TVMQAMET";
constexpr uint32_t kVersion = 1;

void hashPoints(ContentHash& h, const std::vector<Points>& frames) {
  h.add(static_cast<uint64_t>(frames.size()));
  for (const Points& p : frames) {
    h.add(static_cast<uint64_t>(p.rows()));
    h.add(p.data(), static_cast<size_t>(p.size()) * sizeof(float));
  }
}

}  // namespace

uint64_t centerMetricsKey(const std::vector<Points>& centers, uint64_t voxelsKey,
                          const CenterMetricsOptions& options) {
  ContentHash h;
  h.add(std::string("center metrics v1"));
  hashPoints(h, centers);
  h.add(voxelsKey);
  h.add(static_cast<uint64_t>(options.pcaComponents));
  h.add(static_cast<uint64_t>(options.rigidityNeighbours));
  h.add(static_cast<uint64_t>(options.truth != nullptr));
  if (options.truth) hashPoints(h, *options.truth);
  return h.value();
}

uint64_t voxelGridsKey(const std::vector<VoxelGrid>& grids) {
  ContentHash h;
  h.add(static_cast<uint64_t>(grids.size()));
  for (const VoxelGrid& g : grids) {
    const GridSpec& s = g.spec();
    h.add(s.origin.data(), 3 * sizeof(double));
    h.add(s.voxelSize);
    h.add(s.dims.data(), 3 * sizeof(int));
    // Each run with its column: the same voxels give the same words.
    std::vector<int32_t> words;
    words.reserve(static_cast<size_t>(g.runCount()) * 3);
    g.forEachRun([&](int i, int j, const ZRun& r) {
      words.insert(words.end(), {i + s.dims.x() * j, r.begin, r.end});
    });
    h.add(words.data(), words.size() * sizeof(int32_t));
  }
  return h.value();
}

void writeCenterMetricsFile(const std::filesystem::path& file, uint64_t key,
                            const CenterMetricsTable& t) {
  ByteWriter w;
  w.putText(kMagic);
  w.put(kVersion);
  w.put(key);
  w.put(static_cast<int32_t>(t.frames()));
  w.put(static_cast<int32_t>(t.centers()));
  uint32_t mask = 0;
  for (CenterMetric m : t.available())
    mask |= 1u << index(m);
  w.put(mask);
  w.put(t.meanSpacing);
  w.put(t.voxelSize);
  w.put(static_cast<int32_t>(t.pcaComponents));
  w.put(static_cast<int32_t>(t.rigidityNeighbours));
  w.put(t.pcaEnergy);
  w.put(t.pcaResidualEnergy);
  w.putAll(std::span<const int64_t>(t.frameVoxels));
  w.putAll(std::span<const int32_t>(t.cellVoxels));
  for (CenterMetric m : t.available())
    w.putAll(t.values(m));
  w.put(ContentHash().add(w.bytes().data(), w.bytes().size()).value());
  writeFileAtomically(file, w.bytes());
}

namespace {

CenterMetricsTable parse(ByteReader& r, uint64_t key, std::string& whyNot) {
  if (r.getText(kMagic.size()) != kMagic) throw Error("not a metrics cache file");
  if (r.get<uint32_t>() != kVersion) throw Error("written by another version");
  if (r.get<uint64_t>() != key) {
    whyNot = "computed for other centers, voxels or options";
    return {};
  }
  const int32_t F = r.get<int32_t>(), K = r.get<int32_t>();
  const uint32_t mask = r.get<uint32_t>();
  if (F < 0 || K < 0 || mask >= (1u << kCenterMetricCount)) throw Error("bad header");
  const size_t cells = static_cast<size_t>(F) * static_cast<size_t>(K);
  // Sizes against the bytes there before anything is allocated from them.
  if (cells > r.left() || static_cast<size_t>(F) > r.left()) throw Error("bad sizes");
  r.need(40 + 8 * static_cast<size_t>(F) + 4 * cells * (1 + std::popcount(mask)));
  CenterMetricsTable t(F, K);
  t.meanSpacing = r.get<double>();
  t.voxelSize = r.get<double>();
  t.pcaComponents = r.get<int32_t>();
  t.rigidityNeighbours = r.get<int32_t>();
  t.pcaEnergy = r.get<double>();
  t.pcaResidualEnergy = r.get<double>();
  r.getAll(std::span<int64_t>(t.frameVoxels));
  r.getAll(std::span<int32_t>(t.cellVoxels));
  for (CenterMetric m : kCenterMetrics)
    if (mask & (1u << index(m))) {
      t.add(m);
      r.getAll(t.values(m));
    }
  return t;
}

}  // namespace

CachedCenterMetrics readCenterMetricsFile(const std::filesystem::path& file, uint64_t key) {
  CachedCenterMetrics out;
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    out.whyNot = "no cache file";
    return out;
  }
  try {
    const std::string bytes = readFileBytes(file);
    if (bytes.size() < 8) throw Error("too short");
    const std::string_view body(bytes.data(), bytes.size() - 8);
    uint64_t stored;
    std::memcpy(&stored, bytes.data() + body.size(), 8);
    if (ContentHash().add(body.data(), body.size()).value() != stored)
      throw Error("its checksum does not match");
    ByteReader r(body, file.string());
    CenterMetricsTable t = parse(r, key, out.whyNot);
    if (!out.whyNot.empty()) return out;
    if (r.left() != 0) throw Error("bytes after the table");
    out.table = std::move(t);
  } catch (const std::exception& e) {
    out.whyNot = std::string("damaged (") + e.what() + ")";
  }
  return out;
}

}  // namespace tvm
