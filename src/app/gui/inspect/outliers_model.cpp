#include "app/gui/inspect/outliers_model.h"

namespace tvm {

OutliersModel::OutliersModel(QObject* parent) : QAbstractTableModel(parent) {}

void OutliersModel::setRows(std::vector<WorstCenter> rows, double distanceScale) {
  beginResetModel();
  rows_ = std::move(rows);
  scale_ = distanceScale;
  endResetModel();
}

int OutliersModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int OutliersModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant OutliersModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(rows_.size())) return {};
  const WorstCenter& w = rows_[static_cast<size_t>(index.row())];
  const double k = info(w.metric).unit == MetricUnit::Distance ? scale_ : 1.0;
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case Center:
        return w.center;
      case Worst:
        return static_cast<double>(w.magnitude) * k;
      case Value:
        return static_cast<double>(w.value) * k;
      case Frame:
        return w.frame;
      case FramesAbove:
        return w.framesAbove;
      default:
        return {};
    }
  }
  if (role == Qt::TextAlignmentRole) return int(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant OutliersModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::DisplayRole) {
    switch (section) {
      case Center:
        return tr("center");
      case Worst:
        return tr("worst |value|");
      case Value:
        return tr("value");
      case Frame:
        return tr("frame of worst");
      case FramesAbove:
        return tr("frames above threshold");
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case Center:
        return tr("The center's index (the same body part in every frame)");
      case Worst:
        return tr("Its largest magnitude over every frame (distances in mean center spacings)");
      case Value:
        return tr("The signed value there (a ratio's sign says smaller or larger)");
      case Frame:
        return tr("The frame of that value (the first of equals)");
      case FramesAbove:
        return tr("How many frames its magnitude exceeds the threshold");
      default:
        return {};
    }
  }
  return {};
}

}  // namespace tvm
