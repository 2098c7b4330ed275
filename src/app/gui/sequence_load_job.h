#pragma once
// Loads a sequence folder on a worker thread (a BackgroundJob) so the window stays
// responsive; the result, warnings and progress come back as signals on the GUI thread.
//
// One load at a time: start() abandons the running one (cancelled through its Progress
// callback) and its late result is dropped. The destructor cancels and joins.
#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>

#include "pipeline/model/sequence.h"

namespace tvm {

class BackgroundJob;

class SequenceLoadJob : public QObject {
  Q_OBJECT

 public:
  explicit SequenceLoadJob(QObject* parent = nullptr);
  ~SequenceLoadJob() override;

  void start(const QString& folder);
  void cancel();
  bool isRunning() const;

  // False when this build has no sequence reader (the formats layer is not linked in).
  static bool canLoad();

 signals:
  void progress(double fraction, const QString& stage);
  void loaded(std::shared_ptr<const tvm::Sequence> sequence, const QString& folder,
              const QStringList& warnings);
  void failed(const QString& folder, const QString& message);

 private:
  // What the worker hands over; written on the worker before the job's outcome is posted.
  struct Result {
    std::shared_ptr<const Sequence> sequence;
    QStringList warnings;
  };

  BackgroundJob* job_;
  QString folder_;
  std::shared_ptr<Result> result_;
};

}  // namespace tvm
