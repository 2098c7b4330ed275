#pragma once
// The editing engine's headers for Qt code. The pipeline knows nothing of Qt, so its
// identifiers may be Qt's keyword macros (a binder's slots()): the macros are lifted while
// the pipeline's headers are read, whatever Qt header came first.
#pragma push_macro("slots")
#pragma push_macro("signals")
#pragma push_macro("emit")
#undef slots
#undef signals
#undef emit
#include "pipeline/edit/edit_log.h"
#include "pipeline/edit/edit_session.h"
#pragma pop_macro("emit")
#pragma pop_macro("signals")
#pragma pop_macro("slots")
