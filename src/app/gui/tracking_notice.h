#pragma once
// What the window says after a Track… job: frames of the tracked folder that stopped at the
// iteration cap before converging (convergence_report.h, the same finding `tvm track` and
// `tvm inspect` print), read from the folder's tracking.json.
#include <QString>

class QWidget;

namespace tvm {

// The notice for the tracked `folder`, or an empty string when every frame converged or the
// folder keeps no record of its iterations; a record that is there but malformed is named.
QString trackingConvergenceNotice(const QString& folder);

// Shows `notice` over `parent` without blocking it (the window stays usable while it is read);
// the box deletes itself when closed. Object name "trackingNotice".
void showTrackingNoticeBox(QWidget* parent, const QString& notice);

}  // namespace tvm
