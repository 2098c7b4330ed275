#pragma once
// Frame files are ordered by the number they carry, not by their spelling: "mesh_2.obj"
// comes before "mesh_10.obj". The reference tracker's centers files ("mesh_000res_1000_7.bin")
// carry several numbers; the frame index is the last one, so that is the one that counts.
#include <string>
#include <string_view>
#include <vector>

namespace tvm {

// Compares two names digit-run by digit-run (numbers by value, the rest as text).
bool naturalLess(std::string_view a, std::string_view b);

// Orders names by the value of the last number in the name (extension excluded); names
// without a number come first; ties are broken by naturalLess of the whole name.
bool lastNumberLess(std::string_view a, std::string_view b);

// Sorts file names (not paths) with lastNumberLess; stable and deterministic.
void sortByLastNumber(std::vector<std::string>& names);

}  // namespace tvm
