#include "app/gui/edit_tool_actions.h"

#include <QAction>
#include <QActionGroup>
#include <QKeySequence>
#include <QMenu>
#include <QSignalBlocker>
#include <QToolBar>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"

namespace tvm {

EditToolActions::EditToolActions(EditController& edit, QObject* parent)
    : QObject(parent), group_(new QActionGroup(this)) {
  auto make = [&](const QString& name, Qt::Key key, const QString& tip, EditTool tool) {
    auto* action = new QAction(name, group_);
    action->setCheckable(true);
    action->setShortcut(QKeySequence(key));
    action->setShortcutContext(Qt::WindowShortcut);
    action->setToolTip(QStringLiteral("%1 (%2)").arg(tip, QKeySequence(key).toString()));
    connect(action, &QAction::triggered, &edit, [&edit, tool] { edit.input().setTool(tool); });
    return action;
  };
  move_ = make(tr("&Move"), Qt::Key_W, tr("Drag a center in the view plane"), EditTool::Move);
  rotate_ = make(tr("R&otate"), Qt::Key_E,
                 tr("Turn about the selected center around the view axis: drag inside its ring"),
                 EditTool::Rotate);
  scale_ =
      make(tr("&Scale"), Qt::Key_R,
           tr("Grow or shrink about the selected center: drag inside its square"), EditTool::Scale);
  paint_ = make(tr("&Paint"), Qt::Key_P,
                tr("Paint weights or locks into the centers around the one under the mouse "
                   "(Paint dock)"),
                EditTool::Paint);
  move_->setChecked(edit.input().tool() == EditTool::Move);
  rotate_->setChecked(edit.input().tool() == EditTool::Rotate);
  scale_->setChecked(edit.input().tool() == EditTool::Scale);
  paint_->setChecked(edit.input().tool() == EditTool::Paint);
  connect(&edit.input(), &EditInput::toolChanged, this, [this](EditTool tool) {
    const QSignalBlocker blocker(group_);
    (tool == EditTool::Move     ? move_
     : tool == EditTool::Rotate ? rotate_
     : tool == EditTool::Scale  ? scale_
                                : paint_)
        ->setChecked(true);
  });
}

void EditToolActions::addTo(QToolBar* bar, QMenu* menu) const {
  for (QAction* action : group_->actions()) {
    if (bar) bar->addAction(action);
    if (menu) menu->addAction(action);
  }
}

}  // namespace tvm
