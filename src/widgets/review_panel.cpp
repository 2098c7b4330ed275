#include "widgets/review_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

namespace tvm {

namespace {

QString qstr(std::string_view text) {
  return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

}  // namespace

QString noteText(const ReviewNote& note) {
  QStringList parts;
  if (note.firstFrame)
    parts << (*note.firstFrame == *note.lastFrame
                  ? QObject::tr("frame %1").arg(*note.firstFrame)
                  : QObject::tr("frames %1–%2").arg(*note.firstFrame).arg(*note.lastFrame));
  else
    parts << QObject::tr("every frame");
  if (!note.centers.empty()) {
    QStringList centers;
    for (int c : note.centers)
      centers << QString::number(c);
    parts << QObject::tr("centers %1").arg(centers.join(QStringLiteral(", ")));
  }
  return parts.join(QStringLiteral(" · ")) + QStringLiteral(" · ") +
         qstr(noteSeverityNames().name(note.severity)) + QStringLiteral(": ") +
         QString::fromStdString(note.comment);
}

std::vector<int> parseCenters(const QString& text, int centers) {
  std::vector<int> out;
  for (const QString& part :
       text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts)) {
    bool ok = false;
    const int c = part.toInt(&ok);
    if (ok && c >= 0 && c < centers) out.push_back(c);
  }
  return out;
}

ReviewPanel::ReviewPanel(QWidget* parent) : QWidget(parent) {
  author_ = qEnvironmentVariable("USER", tr("reviewer"));
  list_ = new QListWidget(this);
  list_->setObjectName(QStringLiteral("reviewNotes"));
  list_->setToolTip(tr("The review notes; double-click one to show its frame and center"));
  first_ = new QSpinBox(this);
  first_->setObjectName(QStringLiteral("noteFirstFrame"));
  last_ = new QSpinBox(this);
  last_->setObjectName(QStringLiteral("noteLastFrame"));
  allFrames_ = new QCheckBox(tr("every frame"), this);
  allFrames_->setObjectName(QStringLiteral("noteAllFrames"));
  centersEdit_ = new QLineEdit(this);
  centersEdit_->setObjectName(QStringLiteral("noteCenters"));
  centersEdit_->setPlaceholderText(tr("centers, e.g. 17, 204 (optional)"));
  severity_ = new QComboBox(this);
  severity_->setObjectName(QStringLiteral("noteSeverity"));
  for (NoteSeverity s :
       {NoteSeverity::Info, NoteSeverity::Minor, NoteSeverity::Major, NoteSeverity::Critical})
    severity_->addItem(qstr(noteSeverityNames().name(s)), static_cast<int>(s));
  severity_->setToolTip(tr("How much it matters: info, minor, major, critical"));
  comment_ = new QLineEdit(this);
  comment_->setObjectName(QStringLiteral("noteComment"));
  comment_->setPlaceholderText(tr("what is wrong here"));
  add_ = new QPushButton(tr("Add note"), this);
  add_->setObjectName(QStringLiteral("addNote"));
  remove_ = new QPushButton(tr("Remove"), this);
  remove_->setObjectName(QStringLiteral("removeNote"));
  verdict_ = new QComboBox(this);
  verdict_->setObjectName(QStringLiteral("verdict"));
  verdict_->addItem(tr("— none yet —"), -1);
  for (ReviewVerdict v :
       {ReviewVerdict::Approved, ReviewVerdict::NeedsRetracking, ReviewVerdict::Rejected})
    verdict_->addItem(qstr(reviewVerdictNames().name(v)), static_cast<int>(v));
  verdict_->setToolTip(tr("The verdict on the whole sequence; saved with who and when"));
  verdictBy_ = new QLineEdit(author_, this);
  verdictBy_->setObjectName(QStringLiteral("verdictBy"));
  verdictAt_ = new QLabel(this);
  verdictAt_->setObjectName(QStringLiteral("verdictAt"));

  auto* frames = new QHBoxLayout;
  frames->addWidget(first_);
  frames->addWidget(new QLabel(tr("to"), this));
  frames->addWidget(last_);
  frames->addWidget(allFrames_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add_);
  buttons->addWidget(remove_);
  auto* form = new QFormLayout;
  form->addRow(tr("Frames"), frames);
  form->addRow(tr("Centers"), centersEdit_);
  form->addRow(tr("Severity"), severity_);
  form->addRow(tr("Comment"), comment_);
  form->addRow(buttons);
  form->addRow(tr("Verdict"), verdict_);
  form->addRow(tr("By"), verdictBy_);
  form->addRow(tr("At"), verdictAt_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(list_, 1);
  layout->addLayout(form);

  connect(allFrames_, &QCheckBox::toggled, this, [this](bool all) {
    first_->setEnabled(!all);
    last_->setEnabled(!all);
  });
  connect(first_, &QSpinBox::valueChanged, this, [this](int v) {
    if (last_->value() < v) last_->setValue(v);
  });
  connect(add_, &QPushButton::clicked, this, &ReviewPanel::addNote);
  connect(comment_, &QLineEdit::returnPressed, this, &ReviewPanel::addNote);
  connect(remove_, &QPushButton::clicked, this, &ReviewPanel::removeSelectedNote);
  connect(verdict_, &QComboBox::activated, this, &ReviewPanel::setVerdictFromForm);
  connect(list_, &QListWidget::itemDoubleClicked, this,
          [this](QListWidgetItem* item) { emit noteActivated(list_->row(item)); });
  setFrameCount(0);
}

void ReviewPanel::setReview(const Review& review) {
  review_ = review;
  showReview();
}

void ReviewPanel::showReview() {
  list_->clear();
  for (const ReviewNote& note : review_.notes) {
    auto* item = new QListWidgetItem(noteText(note), list_);
    item->setToolTip(QString::fromStdString(note.author + " " + note.created));
  }
  const QSignalBlocker blocker(verdict_);
  const int value = review_.verdict ? static_cast<int>(review_.verdict->value) : -1;
  verdict_->setCurrentIndex(std::max(0, verdict_->findData(value)));
  if (review_.verdict) {
    verdictBy_->setText(QString::fromStdString(review_.verdict->by));
    verdictAt_->setText(QString::fromStdString(review_.verdict->at));
  } else {
    verdictAt_->clear();
  }
}

void ReviewPanel::setFrameCount(int frames) {
  const int last = std::max(0, frames - 1);
  first_->setRange(0, last);
  last_->setRange(0, last);
  setEnabled(frames > 0);
}

void ReviewPanel::setCurrentFrame(int frame) {
  const QSignalBlocker a(first_), b(last_);
  first_->setValue(frame);
  last_->setValue(frame);
}

void ReviewPanel::setSelectedCenter(int center) {
  centersEdit_->setText(center >= 0 ? QString::number(center) : QString());
}

void ReviewPanel::setAuthor(const QString& author) {
  author_ = author;
  verdictBy_->setText(author);
}

void ReviewPanel::addNote() {
  ReviewNote note;
  if (!allFrames_->isChecked()) {
    note.firstFrame = std::min(first_->value(), last_->value());
    note.lastFrame = std::max(first_->value(), last_->value());
  }
  note.centers = parseCenters(centersEdit_->text(), centers_);
  note.comment = comment_->text().trimmed().toStdString();
  note.severity = static_cast<NoteSeverity>(severity_->currentData().toInt());
  note.author = author_.toStdString();
  note.created = utcTimestamp();
  review_.notes.push_back(std::move(note));
  comment_->clear();
  showReview();
  emit reviewEdited();
}

void ReviewPanel::removeSelectedNote() {
  const int row = list_->currentRow();
  if (row < 0 || row >= static_cast<int>(review_.notes.size())) return;
  review_.notes.erase(review_.notes.begin() + row);
  showReview();
  emit reviewEdited();
}

void ReviewPanel::setVerdictFromForm() {
  const int value = verdict_->currentData().toInt();
  if (value < 0) {
    review_.verdict.reset();
  } else {
    Verdict verdict;
    verdict.value = static_cast<ReviewVerdict>(value);
    verdict.by = verdictBy_->text().trimmed().toStdString();
    verdict.at = utcTimestamp();
    review_.verdict = verdict;
  }
  showReview();
  emit reviewEdited();
}

}  // namespace tvm
