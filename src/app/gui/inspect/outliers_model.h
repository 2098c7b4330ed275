#pragma once
// The Outliers table's rows: the worst centers of one metric (worst_centers.h), worst first,
// with the frame of each one's worst value and how many frames exceed the threshold. Cells
// hold numbers (not text) so a QSortFilterProxyModel sorts them as numbers.
#include <QAbstractTableModel>
#include <vector>

#include "pipeline/quality/worst_centers.h"

namespace tvm {

class OutliersModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Center, Worst, Value, Frame, FramesAbove, ColumnCount };

  explicit OutliersModel(QObject* parent = nullptr);

  // `distanceScale` multiplies a distance metric's values (e.g. 1 / mean spacing).
  void setRows(std::vector<WorstCenter> rows, double distanceScale);
  const WorstCenter& row(int r) const { return rows_[static_cast<size_t>(r)]; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<WorstCenter> rows_;
  double scale_ = 1.0;
};

}  // namespace tvm
