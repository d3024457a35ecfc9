#include "rhizo/model/Field.h"

#include <hdf5.h>

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rhizo {

namespace {

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

class ConstantField final : public ScalarField {
public:
  explicit ConstantField(double v) : value_(v) {}
  double value(const Vec3&, double) const override { return value_; }
  std::string describe() const override { return "constant " + number(value_); }

private:
  double value_;
};

/// Piecewise linear interpolation in time; constant outside [time.front(), time.back()].
class TableField final : public ScalarField {
public:
  TableField(std::vector<double> t, std::vector<double> v) : time_(std::move(t)), value_(std::move(v)) {}
  double value(const Vec3&, double t) const override {
    if (t <= time_.front()) return value_.front();
    if (t >= time_.back()) return value_.back();
    const auto k = static_cast<std::size_t>(std::upper_bound(time_.begin(), time_.end(), t) - time_.begin());
    const double w = (t - time_[k - 1]) / (time_[k] - time_[k - 1]);
    return (1.0 - w) * value_[k - 1] + w * value_[k];
  }
  std::string describe() const override { return "table of " + std::to_string(time_.size()) + " points in time"; }

private:
  std::vector<double> time_, value_;
};

class ExpressionField final : public ScalarField {
public:
  explicit ExpressionField(Expression e) : expression_(std::move(e)) {}
  double value(const Vec3& X, double t) const override { return expression_(X[0], X[1], X[2], t); }
  std::string describe() const override { return "expression '" + expression_.text() + "'"; }

private:
  Expression expression_;
};

class NodalField final : public ScalarField {
public:
  NodalField(std::vector<double> v, std::vector<Vec3> X, std::string source)
      : values_(std::move(v)), nodes_(std::move(X)), source_(std::move(source)) {}
  double value(const Vec3& X, double) const override {
    // The nearest node: O(n), for points that are neither nodes nor in an
    // element (not on the assembly path, which passes at_node / in_element).
    double best = std::numeric_limits<double>::infinity();
    std::size_t k_best = 0;
    for (std::size_t k = 0; k < nodes_.size(); ++k) {
      const double d = (nodes_[k] - X).squaredNorm();
      if (d < best) {
        best = d;
        k_best = k;
      }
    }
    return values_.empty() ? 0.0 : values_[k_best];
  }
  double at_node(int node, const Vec3& X, double t) const override {
    if (node < 0 || static_cast<std::size_t>(node) >= values_.size()) return value(X, t);
    return values_[static_cast<std::size_t>(node)];
  }
  double in_element(std::span<const int> nodes, std::span<const double> shape, const Vec3& X,
                    double t) const override {
    double v = 0.0;
    for (std::size_t a = 0; a < nodes.size(); ++a) v += shape[a] * at_node(nodes[a], X, t);
    return v;
  }
  std::string describe() const override { return "nodal values from " + source_; }

private:
  std::vector<double> values_;
  std::vector<Vec3> nodes_;
  std::string source_;
};

/// Closes an HDF5 identifier on scope exit.
struct H5Closer {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5Closer() {
    if (id >= 0) close(id);
  }
};

}  // namespace

std::shared_ptr<const ScalarField> make_constant_field(double value) { return std::make_shared<ConstantField>(value); }

std::shared_ptr<const ScalarField> make_table_field(std::vector<double> time, std::vector<double> value) {
  if (time.empty() || time.size() != value.size())
    throw std::invalid_argument("a table field needs as many values as times, and at least one");
  for (std::size_t k = 1; k < time.size(); ++k)
    if (!(time[k] > time[k - 1]))
      throw std::invalid_argument("'time' must be increasing: " + number(time[k]) + " after " + number(time[k - 1]));
  return std::make_shared<TableField>(std::move(time), std::move(value));
}

std::shared_ptr<const ScalarField> make_expression_field(Expression expression) {
  return std::make_shared<ExpressionField>(std::move(expression));
}

std::shared_ptr<const ScalarField> make_nodal_field(std::vector<double> values, std::vector<Vec3> nodes,
                                                    std::string source) {
  return std::make_shared<NodalField>(std::move(values), std::move(nodes), std::move(source));
}

std::vector<double> read_hdf5_values(const std::string& file, const std::string& dataset) {
  // Errors are reported as exceptions, without HDF5's own error stack on stderr.
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &func, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  struct Restore {
    H5E_auto2_t f;
    void* d;
    ~Restore() { H5Eset_auto2(H5E_DEFAULT, f, d); }
  } restore{func, data};

  const H5Closer f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw std::runtime_error("cannot open HDF5 file '" + file + "'");
  if (H5Lexists(f.id, dataset.c_str(), H5P_DEFAULT) <= 0)
    throw std::runtime_error("HDF5 file '" + file + "' has no dataset '" + dataset + "'");
  const H5Closer d{H5Dopen2(f.id, dataset.c_str(), H5P_DEFAULT), H5Dclose};
  if (d.id < 0) throw std::runtime_error("cannot open dataset '" + dataset + "' of '" + file + "'");
  const H5Closer space{H5Dget_space(d.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  hsize_t dims[2] = {0, 0};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0 || (rank == 2 && dims[1] != 1))
    throw std::runtime_error("dataset '" + dataset + "' of '" + file +
                             "' must be a list of numbers (1-D, or n x 1), one per mesh node");
  std::vector<double> values(static_cast<std::size_t>(dims[0]));
  if (!values.empty() && H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    throw std::runtime_error("cannot read dataset '" + dataset + "' of '" + file + "' as numbers");
  return values;
}

}  // namespace rhizo
