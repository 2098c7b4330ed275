#pragma once
// The mesh targets' second check: what a reader gave, written by the matching writer and read
// again, is the same mesh with the same attributes (floats bit for bit, any NaN equal to any
// NaN), and writing that once more gives the same bytes. A mismatch aborts with what differs.
#include <string>

#include "pipeline/formats/mesh_with_attributes.h"

namespace tvm::fuzz {

// Aborts unless `a` and `b` hold the same geometry and attributes.
void expectSameMesh(const MeshWithAttributes& a, const MeshWithAttributes& b, const char* what);
// Aborts unless the two texts are equal.
void expectSameText(const std::string& a, const std::string& b, const char* what);

}  // namespace tvm::fuzz
