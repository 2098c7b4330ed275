#pragma once
// The viewport's editing tools, as in DCC applications (W, E, R): move a center in the view
// plane, rotate about a pivot around the view axis, scale about a pivot; and P paints the
// brush's per-center weights or lock mask (mask_painter.h), which moves nothing.
namespace tvm {

enum class EditTool { Move, Rotate, Scale, Paint };

}  // namespace tvm
