#include "widgets/history_panel.h"

#include <QListWidget>
#include <QPalette>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace tvm {

HistoryPanel::HistoryPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  list_ = new QListWidget(this);
  list_->setSelectionMode(QAbstractItemView::SingleSelection);
  list_->setWordWrap(true);
  layout->addWidget(list_);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0) emit stateRequested(row);
  });
  setHistory({}, 0);
}

void HistoryPanel::setHistory(const QStringList& steps, int done, int fixed) {
  const QSignalBlocker blocker(list_);
  list_->clear();
  auto* original = new QListWidgetItem(tr("Original"), list_);
  const QColor undone = palette().color(QPalette::Disabled, QPalette::Text);
  for (int i = 0; i < steps.size(); ++i) {
    auto* item = new QListWidgetItem(QStringLiteral("%1. %2").arg(i + 1).arg(steps[i]), list_);
    if (i >= done) item->setForeground(undone);
    if (i < fixed - 1) {
      // Below the last fixed row nothing can be reached: it is shown, not picked.
      item->setFlags(item->flags() & ~(Qt::ItemIsSelectable | Qt::ItemIsEnabled));
      item->setToolTip(tr("Part of the opened folder or beyond the undo memory: cannot be undone"));
    }
  }
  if (fixed > 0) {
    original->setFlags(original->flags() & ~(Qt::ItemIsSelectable | Qt::ItemIsEnabled));
    original->setToolTip(tr("The edits after it cannot be undone"));
  }
  list_->setCurrentRow(done);
}

}  // namespace tvm
