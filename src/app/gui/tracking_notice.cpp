#include "app/gui/tracking_notice.h"

#include <QCoreApplication>
#include <QMessageBox>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pipeline/model/error.h"
#include "pipeline/track/convergence_report.h"

namespace tvm {

QString trackingConvergenceNotice(const QString& folder) {
  std::ifstream in(std::filesystem::path(folder.toStdString()) / "tracking.json");
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
  std::optional<ConvergenceReport> convergence;
  try {
    convergence = convergenceReport(report);
  } catch (const Error& e) {
    return QCoreApplication::translate("TrackingNotice",
                                       "Could not tell whether tracking converged: %1 in %2")
        .arg(QString::fromStdString(e.what()), folder);
  }
  if (!convergence || convergence->converged()) return {};
  const std::string text = describeConvergence(*convergence);
  return QCoreApplication::translate("TrackingNotice",
                                     "Tracking did not converge everywhere: %1 "
                                     "(Sequence > Track…: Iterations per frame, "
                                     "Convergence).")
      .arg(QString::fromStdString(text));
}

void showTrackingNoticeBox(QWidget* parent, const QString& notice) {
  auto* box =
      new QMessageBox(QMessageBox::Warning, QObject::tr("Tracking did not converge everywhere"),
                      notice, QMessageBox::Ok, parent);
  box->setObjectName(QStringLiteral("trackingNotice"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setModal(false);
  box->show();
}

}  // namespace tvm
