#pragma once
// What the SQP solves: min cᵀz s.t. g(z) <= 0, lower <= z <= upper, with a linear objective (knotspan's is T).
// Values come for every row, derivatives only for the rows the solver asks for: its QPs hold the rows near
// their limits, and a problem with many samples need not differentiate the others. Kept free of project
// headers so the solver is testable on its own.
#include <Eigen/Core>
#include <vector>

#include "planner/sqp/sparse_rows.hpp"

namespace knotspan::sqp {

class Nlp {
 public:
  virtual ~Nlp() = default;
  virtual int num_variables() const = 0;
  virtual int num_rows() const = 0;
  virtual const Eigen::VectorXd& cost() const = 0;  // c
  virtual const Eigen::VectorXd& lower() const = 0;
  virtual const Eigen::VectorXd& upper() const = 0;
  // Per-row acceptance tolerance on g (a point with every g_i <= tolerance_i counts as feasible).
  virtual const Eigen::VectorXd& tolerances() const = 0;
  // g(z), every row (one evaluation).
  virtual void values(const Eigen::VectorXd& z, Eigen::VectorXd& g) = 0;
  // dg/dz of `rows` (ascending row indices) at the z of the last values() call: rows.size() x variables,
  // row by row in ascending columns (sparse_rows.hpp; a row's zeros need not be written).
  virtual void jacobian(const std::vector<int>& rows, SparseRows& J) = 0;
  // From the next values() call on, the caller needs exact values only of the rows in `exact` and of the
  // rows within `activity` tolerances of their limit (g_i >= −activity · tolerance_i); any other row may be
  // reported as any value below −activity · tolerance_i (knotspan: a link certainly far from every obstacle
  // is not measured). Default: every value exact.
  virtual void relax_far_rows(double /*activity*/, const std::vector<int>& /*exact*/) {}
  // Polled once per evaluation: true stops the solve (time limit, cancellation, evaluation budget).
  virtual bool should_stop() { return false; }
  // Partial separability, if the problem has it (partitioned_model.hpp): the rows fall into elements, each
  // row depending only on the variables of its element (ascending; every variable in some element).
  // 0 elements: no structure declared, one dense model.
  virtual int num_elements() const { return 0; }
  virtual int element_of_row(int /*row*/) const { return 0; }
  virtual std::vector<int> element_variables(int /*element*/) const { return {}; }

  // g and the Jacobian of every row at z, dense.
  void evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& g, Eigen::MatrixXd& J) {
    values(z, g);
    std::vector<int> all(static_cast<std::size_t>(num_rows()));
    for (int i = 0; i < num_rows(); ++i) all[static_cast<std::size_t>(i)] = i;
    SparseRows rows;
    jacobian(all, rows);
    J = rows.to_dense();
  }
};

// An Nlp whose derivatives come as one dense Jacobian (small problems, tests): the rows asked for are picked
// from it.
class DenseNlp : public Nlp {
 public:
  // g(z) and, if J is not null, dg/dz (rows x variables).
  virtual void evaluate_dense(const Eigen::VectorXd& z, Eigen::VectorXd& g, Eigen::MatrixXd* J) = 0;

  void values(const Eigen::VectorXd& z, Eigen::VectorXd& g) override {
    z_ = z;
    evaluate_dense(z, g, nullptr);
  }
  void jacobian(const std::vector<int>& rows, SparseRows& J) override {
    Eigen::VectorXd g;
    Eigen::MatrixXd full;
    evaluate_dense(z_, g, &full);
    J.reset(static_cast<int>(full.cols()), static_cast<int>(rows.size()));
    for (int row : rows) J.append_dense_row(full.data() + row, static_cast<int>(full.rows()));
  }

 private:
  Eigen::VectorXd z_;
};

}  // namespace knotspan::sqp
