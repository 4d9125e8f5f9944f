// Error types of dropgrid. Every error that reaches the user is one of these, with a message
// that names the offending item; the command-line program prints it on one line and exits
// non-zero.
//   ModelError      invalid model content; `key` is the key path ("members[3].nodes") that io/
//                   maps back to a file and line.
//   MechanismError  massless DOFs not held by stiffness (K22 singular); names node and DOF.
//   SolverError     a numerical library failed (out of memory, no convergence).
#pragma once

#include <stdexcept>
#include <string>

namespace dropgrid {

class ModelError : public std::runtime_error {
 public:
  ModelError(std::string key, const std::string& message)
      : std::runtime_error(key.empty() ? message : key + ": " + message), key_(std::move(key)), what_(message) {}
  const std::string& key() const { return key_; }
  /// The message without the key.
  const std::string& message() const { return what_; }

 private:
  std::string key_;
  std::string what_;
};

class MechanismError : public std::runtime_error {
 public:
  MechanismError(int node_id, std::string dof, const std::string& message)
      : std::runtime_error(message), node_id_(node_id), dof_(std::move(dof)) {}
  int node_id() const { return node_id_; }
  const std::string& dof() const { return dof_; }

 private:
  int node_id_;
  std::string dof_;
};

class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dropgrid
