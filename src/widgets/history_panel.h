#pragma once
// The history dock: "Original" and then one row per step (with its parameters), undone
// steps greyed. Clicking a row asks to go back (or forward) to the state after it.
#include <QStringList>
#include <QWidget>

class QListWidget;

namespace tvm {

class HistoryPanel : public QWidget {
  Q_OBJECT

 public:
  explicit HistoryPanel(QWidget* parent = nullptr);

  // `steps` oldest first; the first `done` are applied, and no state before the first
  // `fixed` can be reached (shown greyed out and not pickable). From the model: no signal
  // back.
  void setHistory(const QStringList& steps, int done, int fixed = 0);
  QListWidget* list() const { return list_; }

 signals:
  // The user picked the state with `done` steps applied.
  void stateRequested(int done);

 private:
  QListWidget* list_;
};

}  // namespace tvm
