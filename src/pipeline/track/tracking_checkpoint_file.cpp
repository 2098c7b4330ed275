#include "pipeline/track/tracking_checkpoint_file.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/out_of_memory.h"
#include "pipeline/model/error.h"

namespace tvm {
namespace {

constexpr char kMagic[8] = {'T', 'V', 'M', 'T', 'R', 'K', 'S', '1'};

class Writer {
 public:
  template <typename T>
  void put(const T& value) {
    const char* p = reinterpret_cast<const char*>(&value);
    bytes.append(p, sizeof(T));
  }
  void put(const Points& points) {
    put(static_cast<uint64_t>(points.rows()));
    bytes.append(reinterpret_cast<const char*>(points.data()),
                 sizeof(float) * static_cast<size_t>(points.size()));
  }
  std::string bytes;
};

class Reader {
 public:
  Reader(std::string bytes, std::string name) : bytes_(std::move(bytes)), name_(std::move(name)) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  Points points() {
    const uint64_t rows = get<uint64_t>();
    need(rows, 3 * sizeof(float));
    Points p(static_cast<Eigen::Index>(rows), 3);
    if (rows > 0) std::memcpy(p.data(), bytes_.data() + at_, rows * 3 * sizeof(float));
    // A resumed run builds k-d trees over these: NaN would break their ordering.
    if (!p.allFinite())
      throw Error(name_ + ": a center at byte " + std::to_string(at_) +
                  " is not finite (expected finite coordinates)");
    at_ += rows * 3 * sizeof(float);
    return p;
  }
  void need(uint64_t n) const { need(n, 1); }
  // `count` items of `size` bytes must follow; compared by division, since a count read
  // from the file times the size can wrap around 2^64 and pass.
  void need(uint64_t count, uint64_t size) const {
    if (count > (bytes_.size() - at_) / size)
      throw Error(name_ + ": tracking state cut short at byte " + std::to_string(at_) +
                  " (expected " + std::to_string(count) + " × " + std::to_string(size) +
                  " more bytes, " + std::to_string(bytes_.size() - at_) + " follow)");
  }
  bool atEnd() const { return at_ == bytes_.size(); }

 private:
  std::string bytes_;
  std::string name_;
  size_t at_ = 0;
};

}  // namespace

void writeTrackingCheckpoint(const std::filesystem::path& file, const TrackingCheckpoint& c) {
  Writer w;
  w.bytes.append(kMagic, sizeof kMagic);
  w.put(static_cast<uint64_t>(c.framesDone));
  w.put(c.firstCenters);
  w.put(c.previous);
  w.put(c.beforePrevious);
  w.put(static_cast<uint64_t>(c.affinityFilter.size()));
  w.bytes.append(reinterpret_cast<const char*>(c.affinityFilter.data()),
                 sizeof(float) * c.affinityFilter.size());
  w.put(static_cast<uint64_t>(c.lastCells.size()));
  for (const CellMoments& m : c.lastCells) {
    w.put(m.count);
    for (int k = 0; k < 3; ++k)
      w.put(m.mean[k]);
    for (int k = 0; k < 9; ++k)
      w.put(m.second.data()[k]);
  }
  writeFileAtomically(file, w.bytes);
}

TrackingCheckpoint readTrackingCheckpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw Error(file.string() +
                ": tracking state not found (expected the file an interrupted "
                "`tvm track` leaves)");
  in.close();
  return guardMemory(file,
                     [&] { return parseTrackingCheckpoint(readFileBytes(file), file.string()); });
}

TrackingCheckpoint parseTrackingCheckpoint(std::string bytes, const std::string& fileName) {
  Reader r(std::move(bytes), fileName);
  char magic[sizeof kMagic];
  for (char& m : magic)
    m = r.get<char>();
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw Error(fileName + ": not a tracking state of this version (expected 'TVMTRKS1')");
  TrackingCheckpoint c;
  c.framesDone = r.get<uint64_t>();
  c.firstCenters = r.points();
  c.previous = r.points();
  c.beforePrevious = r.points();
  const uint64_t pairs = r.get<uint64_t>();
  r.need(pairs, sizeof(float));
  c.affinityFilter.resize(pairs);
  for (float& f : c.affinityFilter)
    f = r.get<float>();
  const uint64_t cells = r.get<uint64_t>();
  r.need(cells, sizeof(int64_t) + 12 * sizeof(double));
  c.lastCells.resize(cells);
  for (CellMoments& m : c.lastCells) {
    m.count = r.get<int64_t>();
    for (int k = 0; k < 3; ++k)
      m.mean[k] = r.get<double>();
    for (int k = 0; k < 9; ++k)
      m.second.data()[k] = r.get<double>();
  }
  if (!r.atEnd()) throw Error(fileName + ": trailing bytes after the tracking state");
  return c;
}

}  // namespace tvm
