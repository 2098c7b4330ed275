#include "support/crash_reproducers.h"

#include <fstream>

namespace tvm::test {

namespace {

// A binary PLY header whose last line has no line break.
std::string plyHeaderWithoutLastBreak(const std::string& vertexCount) {
  return "ply\nformat binary_little_endian 1.0\nelement vertex " + vertexCount +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
         "property list uchar int vertex_indices\nend_header";
}

}  // namespace

const std::vector<CrashReproducer>& crashReproducers() {
  static const std::vector<CrashReproducer> all = {
      // Issue 17: `tvm info` aborted with std::bad_alloc. No OFF keyword, no line break: the
      // cursor went one past the end, so the size check saw 2^64 − 1 bytes left.
      {"off-16-bytes-bad-alloc",
       {{"a.off", " 096551724138 -0"}},
       "a.off",
       "vertex count 096551724138 does not fit"},
      // Issue 17: the face array was reserved for 3 × 10^11 corners (off_format.cpp:77).
      {"off-face-count-reserve",
       {{"a.off", "OFF\n1 99999999999\n0 0 0"}},
       "a.off",
       "face count 99999999999 does not fit"},
      // Issue 17: a 19-digit integer overflowed a signed multiply (text_scan.h:105) and came
      // back negative: here it was taken for a vertex count.
      {"off-19-digit-count",
       {{"a.off", "OFF\n9999999999999999999 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"}},
       "a.off",
       "vertex count 9999999999999999999 does not fit"},
      {"off-19-digit-index",
       {{"a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9999999999999999999\n"}},
       "a.off",
       "vertex index 9999999999999999999 out of range (expected 0..2)"},
      {"obj-19-digit-index",
       {{"a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9999999999999999999\n"}},
       "a.obj",
       "face index 9999999999999999999 out of range (expected at most 2147483647)"},
      // The PLY reader's line cursor went one past the end the same way: a header without a
      // last line break passed every size check, then allocated (or read past the data).
      {"ply-header-without-break-bad-alloc",
       {{"a.ply", plyHeaderWithoutLastBreak("99999999999")}},
       "a.ply",
       "truncated"},
      {"ply-header-without-break-overread",
       {{"a.ply", plyHeaderWithoutLastBreak("3")}},
       "a.ply",
       "truncated"},
  };
  return all;
}

void writeReproducer(const CrashReproducer& reproducer, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  for (const auto& [name, bytes] : reproducer.files) {
    const std::filesystem::path file = folder / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
}

}  // namespace tvm::test
