#include "pipeline/track/voxel_grids_file.h"

#include <cmath>
#include <cstring>
#include <system_error>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/byte_buffer.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/model/content_hash.h"

namespace tvm {

namespace {

constexpr std::string_view kMagic = "TVMVOXEL";
constexpr uint32_t kVersion = 1;

void writeGrid(ByteWriter& w, const VoxelGrid& g, InsideTest test) {
  const GridSpec& s = g.spec();
  w.putAll(std::span<const double>(s.origin.data(), 3));
  w.put(s.voxelSize);
  w.putAll(std::span<const int>(s.dims.data(), 3));
  w.put(static_cast<uint8_t>(test));
  w.put(static_cast<uint32_t>(g.runCount()));
  std::vector<uint32_t> perColumn(static_cast<size_t>(s.dims.x()) * s.dims.y(), 0);
  std::vector<int32_t> runs;
  runs.reserve(static_cast<size_t>(g.runCount()) * 2);
  g.forEachRun([&](int i, int j, const ZRun& r) {
    ++perColumn[static_cast<size_t>(i) + static_cast<size_t>(s.dims.x()) * j];
    runs.insert(runs.end(), {r.begin, r.end});
  });
  w.putAll(std::span<const uint32_t>(perColumn));
  w.putAll(std::span<const int32_t>(runs));
}

VoxelGrid readGrid(ByteReader& r, InsideTest& test) {
  GridSpec s;
  r.getAll(std::span<double>(s.origin.data(), 3));
  s.voxelSize = r.get<double>();
  r.getAll(std::span<int>(s.dims.data(), 3));
  const uint8_t t = r.get<uint8_t>();
  if (t > static_cast<uint8_t>(InsideTest::WindingNumber)) throw Error("bad inside test");
  test = static_cast<InsideTest>(t);
  const uint32_t runCount = r.get<uint32_t>();
  if ((s.dims.array() < 1).any() || (s.dims.array() > 65536).any())
    throw Error("bad grid dimensions");
  if (!s.origin.allFinite() || !std::isfinite(s.voxelSize) || !(s.voxelSize > 0))
    throw Error("bad grid placement");
  const size_t columns = static_cast<size_t>(s.dims.x()) * static_cast<size_t>(s.dims.y());
  r.need(4 * columns + 8 * static_cast<size_t>(runCount));
  std::vector<uint32_t> perColumn(columns);
  r.getAll(std::span<uint32_t>(perColumn));
  std::vector<std::vector<ZRun>> columnRuns(columns);
  uint64_t seen = 0;
  for (size_t c = 0; c < columns; ++c) {
    seen += perColumn[c];
    if (seen > runCount) throw Error("more runs in columns than stored");
    int32_t last = 0;
    for (uint32_t k = 0; k < perColumn[c]; ++k) {
      ZRun run{r.get<int32_t>(), r.get<int32_t>()};
      if (run.begin < last || run.end <= run.begin || run.end > s.dims.z())
        throw Error("runs not sorted, empty or beyond the grid");
      last = run.end;
      columnRuns[c].push_back(run);
    }
  }
  if (seen != runCount) throw Error("fewer runs in columns than stored");
  return VoxelGrid(s, columnRuns);
}

}  // namespace

uint64_t voxelizationKey(const Sequence& sequence, const VoxelizerOptions& options) {
  ContentHash h;
  h.add(std::string("voxelization v1"));
  h.add(static_cast<uint64_t>(options.resolution));
  h.add(static_cast<uint64_t>(options.sequenceVoxelSize));
  h.add(static_cast<uint64_t>(options.insideTest));
  h.add(options.beta);
  if (options.sharedVoxelSize > 0) h.add(options.sharedVoxelSize);  // older keys stay valid
  h.add(static_cast<uint64_t>(sequence.frames.size()));
  for (const Frame& f : sequence.frames) {
    h.add(static_cast<uint64_t>(f.vertices.rows()));
    h.add(f.vertices.data(), static_cast<size_t>(f.vertices.size()) * sizeof(float));
    h.add(static_cast<uint64_t>(f.triangles.rows()));
    h.add(f.triangles.data(), static_cast<size_t>(f.triangles.size()) * sizeof(int32_t));
  }
  return h.value();
}

void writeVoxelGridsFile(const std::filesystem::path& file, uint64_t key,
                         const SequenceVoxels& voxels) {
  ByteWriter w;
  w.putText(kMagic);
  w.put(kVersion);
  w.put(key);
  w.put(static_cast<uint32_t>(voxels.grids.size()));
  w.put(voxels.voxelSize);
  for (size_t f = 0; f < voxels.grids.size(); ++f)
    writeGrid(w, voxels.grids[f],
              f < voxels.testUsed.size() ? voxels.testUsed[f] : InsideTest::Automatic);
  w.put(ContentHash().add(w.bytes().data(), w.bytes().size()).value());
  writeFileAtomically(file, w.bytes());
}

std::optional<SequenceVoxels> readVoxelGridsFile(const std::filesystem::path& file, uint64_t key,
                                                 std::string* whyNot) {
  const auto fail = [&](std::string why) -> std::optional<SequenceVoxels> {
    if (whyNot) *whyNot = std::move(why);
    return std::nullopt;
  };
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) return fail("no cache file");
  try {
    const std::string bytes = readFileBytes(file);
    if (bytes.size() < 8) throw Error("too short");
    const std::string_view body(bytes.data(), bytes.size() - 8);
    uint64_t stored;
    std::memcpy(&stored, bytes.data() + body.size(), 8);
    if (ContentHash().add(body.data(), body.size()).value() != stored)
      throw Error("its checksum does not match");
    ByteReader r(body, file.string());
    if (r.getText(kMagic.size()) != kMagic) throw Error("not a voxel cache file");
    if (r.get<uint32_t>() != kVersion) throw Error("written by another version");
    if (r.get<uint64_t>() != key) return fail("made for other meshes or options");
    const uint32_t frames = r.get<uint32_t>();
    if (frames > r.left()) throw Error("bad frame count");
    SequenceVoxels voxels;
    voxels.voxelSize = r.get<double>();
    voxels.grids.resize(frames);
    voxels.testUsed.resize(frames);
    for (uint32_t f = 0; f < frames; ++f)
      voxels.grids[f] = readGrid(r, voxels.testUsed[f]);
    if (r.left() != 0) throw Error("bytes after the grids");
    return voxels;
  } catch (const std::exception& e) {
    return fail(std::string("damaged (") + e.what() + ")");
  }
}

SequenceVoxels voxelizeSequenceCached(const Sequence& sequence, const VoxelizerOptions& options,
                                      const std::filesystem::path& cache, const Progress& progress,
                                      bool* fromCache) {
  if (fromCache) *fromCache = false;
  if (cache.empty()) return voxelizeSequence(sequence, options, progress);
  const uint64_t key = voxelizationKey(sequence, options);
  if (std::optional<SequenceVoxels> cached = readVoxelGridsFile(cache, key)) {
    if (fromCache) *fromCache = true;
    return std::move(*cached);
  }
  SequenceVoxels voxels = voxelizeSequence(sequence, options, progress);
  writeVoxelGridsFile(cache, key, voxels);
  return voxels;
}

}  // namespace tvm
