#pragma once
// The viewport's editing tools, as in DCC applications (W, E, R): move a center in the view
// plane, rotate about a pivot around the view axis, scale about a pivot.
namespace tvm {

enum class EditTool { Move, Rotate, Scale };

}  // namespace tvm
