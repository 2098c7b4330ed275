#include "app/gui/track_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <chrono>
#include <filesystem>
#include <limits>

#include "app/gui/background_job.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/tracking_run.h"
#include "widgets/enum_combo.h"

namespace tvm {

namespace {

QSpinBox* intBox(QWidget* parent, int low, int high, const QString& tip) {
  auto* box = new QSpinBox(parent);
  box->setRange(low, high);
  box->setToolTip(tip);
  return box;
}

QDoubleSpinBox* realBox(QWidget* parent, double low, double high, int decimals,
                        const QString& tip) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(low, high);
  box->setDecimals(decimals);
  box->setToolTip(tip);
  return box;
}

std::filesystem::path toPath(const QString& path) {
  return QFile::encodeName(path).toStdString();
}

}  // namespace

// Long but flat: one form row per tracker parameter, then the buttons and their wiring.
// The tracker's parameters, one row each, as `tvm track` names them.
QFormLayout* TrackDialog::buildForm() {
  auto* form = new QFormLayout;
  centers_ = intBox(this, 1, 1000000, tr("Centers K tracked through the sequence"));
  form->addRow(tr("Centers"), centers_);
  grid_ = intBox(this, 8, 4096, tr("Voxels along the longest side of the bounding box"));
  form->addRow(tr("Grid"), grid_);
  seed_ =
      intBox(this, 0, std::numeric_limits<int>::max(), tr("Seed of the first frame's sampling"));
  form->addRow(tr("Seed"), seed_);
  lloyd_ = intBox(this, 0, 100000, tr("Lloyd steps on the first frame"));
  form->addRow(tr("Lloyd iterations"), lloyd_);
  inside_ = new QComboBox(this);
  addEnumItems(*inside_, insideTestNames());
  inside_->setToolTip(
      tr("Inside test: parity rays for watertight meshes, the winding number for open ones, or "
         "chosen per frame"));
  form->addRow(tr("Voxelizer"), inside_);
  perFrameVoxels_ = new QCheckBox(tr("Size each frame's voxels from its own box"), this);
  form->addRow(QString(), perFrameVoxels_);
  beta_ = realBox(this, 0.0, 1000.0, 3, tr("Data term weight β"));
  form->addRow(tr("β"), beta_);
  // The elastic term (tracking_settings.h): the defaults are the tracker's own, read from
  // TrackingSettings so the tips cannot drift from them.
  const TrackingSettings defaults;
  restWeight_ = realBox(
      this, 0.0, 1000.0, 3,
      tr("Weight λ of the elastic term: pulls each neighbourhood of centers back to its shape "
         "on frame 0 (up to a rigid motion), so voxel noise does not pile up from frame to "
         "frame. 0 = the published method. Default %1 (tvm track --rest-weight)")
          .arg(defaults.restShapeWeight));
  form->addRow(tr("Rest-shape weight λ"), restWeight_);
  // τ > 0: the weight λ exp(−(e/τ)²) is undefined at τ = 0.
  restTolerance_ = realBox(
      this, 0.01, 1000.0, 3,
      tr("Tolerance τ in voxels: where a neighbourhood deviates from its frame-0 shape by "
         "more than about τ (a bending joint), the elastic term lets go (weight λ exp(−(e/τ)²)). "
         "Default %1 (tvm track --rest-tolerance)")
          .arg(defaults.restShapeTolerance));
  restTolerance_->setSuffix(tr(" voxels"));
  form->addRow(tr("Rest-shape tolerance τ"), restTolerance_);
  maxIterations_ = intBox(this, 1, 100000, tr("Tracking iterations per frame"));
  form->addRow(tr("Iterations per frame"), maxIterations_);
  convergence_ = realBox(this, 0.0, 10.0, 4, tr("Stop below this move (× voxel size)"));
  form->addRow(tr("Convergence"), convergence_);
  alpha_ = realBox(this, 0.0, 1.0, 4, tr("Affinity temporal filter α"));
  form->addRow(tr("Affinity α"), alpha_);
  filter_ = new QComboBox(this);
  addEnumItems(*filter_, affinityFilterNames());
  filter_->setToolTip(tr("Affinity update: the IIR filter, or the minimum over frames"));
  form->addRow(tr("Affinity filter"), filter_);
  refine_ = new QCheckBox(tr("Refine (tvm track --refine)"), this);
  refine_->setToolTip(
      tr("After tracking, drop the most irregular centers and refine forward and backward "
         "over the whole sequence (slower)"));
  form->addRow(QString(), refine_);
  format_ = new QComboBox(this);
  addEnumItems(*format_, centersFormatNames());
  form->addRow(tr("Centers files"), format_);
  output_ = new QLineEdit(this);
  output_->setToolTip(tr("A new folder; the input is never written"));
  form->addRow(tr("Output folder"), output_);
  return form;
}

TrackDialog::TrackDialog(std::shared_ptr<const Sequence> sequence, const QString& inputFolder,
                         QWidget* parent)
    : QDialog(parent),
      sequence_(std::move(sequence)),
      input_(inputFolder),
      job_(new BackgroundJob(this)) {
  setWindowTitle(tr("Track the sequence"));
  QFormLayout* form = buildForm();
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->hide();
  track_ = new QPushButton(tr("Track"), this);
  track_->setDefault(true);
  resume_ = new QPushButton(tr("Resume"), this);
  resume_->setToolTip(tr("Continue the interrupted run in the output folder with its settings"));
  resume_->hide();
  cancel_ = new QPushButton(tr("Cancel"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  buttons->addWidget(resume_);
  buttons->addWidget(track_);
  buttons->addWidget(cancel_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addLayout(buttons);

  connect(track_, &QPushButton::clicked, this, &TrackDialog::start);
  connect(resume_, &QPushButton::clicked, this, &TrackDialog::resume);
  connect(output_, &QLineEdit::textChanged, this, &TrackDialog::checkForInterruptedRun);
  connect(cancel_, &QPushButton::clicked, this, &TrackDialog::cancel);
  connect(job_, &BackgroundJob::progress, this, [this](double fraction, const QString& stage) {
    progress_->setValue(static_cast<int>(fraction * 1000.0));
    progress_->setFormat(stage + QStringLiteral(" %p%"));
  });
  connect(job_, &BackgroundJob::finished, this, &TrackDialog::onFinished);

  setSettings(TrackingSettings{});
  const std::filesystem::path input = toPath(input_);
  if (!input.empty())
    output_->setText(QString::fromStdString(
        defaultSaveFolder(input, std::chrono::system_clock::now()).string()));
  // Names to find them by (findChild), as a Designer form would give.
  centers_->setObjectName(QStringLiteral("centers"));
  grid_->setObjectName(QStringLiteral("grid"));
  seed_->setObjectName(QStringLiteral("seed"));
  inside_->setObjectName(QStringLiteral("inside"));
  refine_->setObjectName(QStringLiteral("refine"));
  restWeight_->setObjectName(QStringLiteral("restWeight"));
  restTolerance_->setObjectName(QStringLiteral("restTolerance"));
  track_->setObjectName(QStringLiteral("track"));
  resume_->setObjectName(QStringLiteral("resume"));
  cancel_->setObjectName(QStringLiteral("cancel"));
  progress_->setObjectName(QStringLiteral("progress"));
}

TrackDialog::~TrackDialog() {
  job_->abandon();
}

void TrackDialog::setSettings(const TrackingSettings& s) {
  centers_->setValue(s.sampling.centers);
  grid_->setValue(s.voxelizer.resolution);
  seed_->setValue(static_cast<int>(s.sampling.seed));
  lloyd_->setValue(s.sampling.iterations);
  setCurrentEnum(*inside_, insideTestNames(), s.voxelizer.insideTest);
  perFrameVoxels_->setChecked(!s.voxelizer.sequenceVoxelSize);
  beta_->setValue(s.beta);
  restWeight_->setValue(s.restShapeWeight);
  restTolerance_->setValue(s.restShapeTolerance);
  maxIterations_->setValue(s.maxIterations);
  convergence_->setValue(s.convergence);
  alpha_->setValue(s.alpha);
  setCurrentEnum(*filter_, affinityFilterNames(), s.filter);
  refine_->setChecked(s.refinement.has_value());
}

TrackingSettings TrackDialog::settings() const {
  TrackingSettings s;
  s.sampling.centers = centers_->value();
  s.voxelizer.resolution = grid_->value();
  s.sampling.seed = static_cast<uint64_t>(seed_->value());
  s.sampling.iterations = lloyd_->value();
  s.voxelizer.insideTest = currentEnum(*inside_, insideTestNames());
  s.voxelizer.sequenceVoxelSize = !perFrameVoxels_->isChecked();
  s.beta = beta_->value();
  s.restShapeWeight = restWeight_->value();
  s.restShapeTolerance = restTolerance_->value();
  s.maxIterations = maxIterations_->value();
  s.convergence = convergence_->value();
  s.alpha = alpha_->value();
  s.filter = currentEnum(*filter_, affinityFilterNames());
  if (refine_->isChecked()) s.refinement = RefinementOptions{};
  return s;
}

CentersFormat TrackDialog::centersFormat() const {
  return currentEnum(*format_, centersFormatNames());
}

QString TrackDialog::outputFolder() const {
  return output_->text();
}

void TrackDialog::setOutputFolder(const QString& folder) {
  output_->setText(folder);
}

bool TrackDialog::isRunning() const {
  return job_->isRunning();
}

bool TrackDialog::start() {
  if (job_->isRunning() || !sequence_) return false;
  const QString output = output_->text().trimmed();
  if (output.isEmpty()) {
    status_->setText(tr("Choose an output folder."));
    return false;
  }
  const std::filesystem::path target = toPath(output), input = toPath(input_);
  const TrackingSettings settings = this->settings();
  const CentersFormat format = centersFormat();
  auto written = std::make_shared<QString>();
  written_ = written;
  std::shared_ptr<const Sequence> sequence = sequence_;
  resuming_ = false;
  setRunning(true);
  status_->setText(tr("Tracking %1 centers…").arg(settings.sampling.centers));
  // The run `tvm track` makes: frame by frame, so a cancel keeps the finished frames.
  job_->start([sequence, settings, format, target, input, written](const Progress& progress) {
    const TrackingRun run =
        trackIntoNewFolder(*sequence, settings, format, target, input, progress);
    *written = QString::fromStdString(run.folder.string());
  });
  return true;
}

void TrackDialog::checkForInterruptedRun() {
  interrupted_ = false;
  const std::filesystem::path folder = toPath(output_->text().trimmed());
  std::error_code ignored;
  if (!folder.empty() && std::filesystem::is_directory(folder, ignored)) {
    try {
      const InterruptedRun run = readInterruptedRun(folder);
      interrupted_ = true;
      status_->setText(tr("This folder holds an interrupted run (%1 of %2 frames tracked, %3 "
                          "centers): Resume continues it with its own settings.")
                           .arg(run.framesDone)
                           .arg(run.frameCount)
                           .arg(run.settings.sampling.centers));
    } catch (const Error& e) {
      status_->setText(tr("The output folder exists and holds no interrupted run (%1); "
                          "choose a new folder.")
                           .arg(QString::fromStdString(e.what())));
    }
  } else {
    status_->clear();
  }
  resume_->setVisible(interrupted_);
  track_->setDefault(!interrupted_);
  resume_->setDefault(interrupted_);
}

bool TrackDialog::resume() {
  if (job_->isRunning() || !sequence_ || !interrupted_) return false;
  const std::filesystem::path folder = toPath(output_->text().trimmed());
  auto written = std::make_shared<QString>();
  written_ = written;
  std::shared_ptr<const Sequence> sequence = sequence_;
  resuming_ = true;
  setRunning(true);
  status_->setText(tr("Resuming the interrupted run…"));
  job_->start([sequence, folder, written](const Progress& progress) {
    const TrackingRun run = resumeTrackingRun(*sequence, folder, progress);
    *written = QString::fromStdString(run.folder.string());
  });
  return true;
}

void TrackDialog::cancel() {
  if (job_->isRunning()) {
    job_->cancel();
    status_->setText(tr("Cancelling…"));
  } else {
    reject();
  }
}

void TrackDialog::waitForJob() {
  job_->wait();
}

void TrackDialog::setRunning(bool running) {
  for (QWidget* field : findChildren<QWidget*>()) {
    if (field != cancel_ && field != progress_ && field != status_ &&
        (qobject_cast<QSpinBox*>(field) || qobject_cast<QDoubleSpinBox*>(field) ||
         qobject_cast<QComboBox*>(field) || qobject_cast<QCheckBox*>(field) ||
         qobject_cast<QLineEdit*>(field) || field == track_ || field == resume_))
      field->setEnabled(!running);
  }
  progress_->setValue(0);
  progress_->setVisible(running);
}

void TrackDialog::onFinished(bool wasCancelled, const QString& error) {
  setRunning(false);
  if (wasCancelled) {
    // A run cancelled after its first frame keeps the finished frames (as `tvm track` on
    // Ctrl-C): the folder then offers Resume.
    checkForInterruptedRun();
    if (interrupted_)
      status_->setText(resuming_ ? tr("Resuming cancelled; the frames tracked so far stay in the "
                                      "folder and can be resumed again.")
                                 : tr("Tracking cancelled; the frames tracked so far stay in the "
                                      "folder and Resume continues them."));
    else
      status_->setText(tr("Tracking cancelled; nothing was written."));
    emit cancelled();
    return;
  }
  if (!error.isEmpty()) {
    status_->setText(error);
    emit failed(error);
    return;
  }
  const QString folder = written_ ? *written_ : QString();
  status_->setText(tr("Tracked into %1").arg(QDir::toNativeSeparators(folder)));
  emit tracked(folder);
  accept();
}

}  // namespace tvm
