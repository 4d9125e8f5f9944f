// The error taxonomy of dropgrid: every exception that reaches a user is one of these, with a
// message that names the offending item; the command-line program prints it on one line and
// exits non-zero.
//
//   core (this file)
//     ModelError        invalid model content, found by validate() or while building; `key` is
//                       the key path ("members[3].nodes") that io/ maps back to file and line.
//     MechanismError    massless DOFs not held by stiffness (K22 singular); names node and DOF.
//     SolverError       a numerical library failed for good (out of memory, no convergence, a
//                       SUNDIALS flag, analysis.max_steps); simulate() turns it into an
//                       incomplete result, other entry points let it through.
//     RecoverableError  a SolverError of one trial state only (a right-hand side or Newton
//                       solve that cannot be evaluated there): the integrator adapter tells
//                       SUNDIALS so (+1), and CVODE retries with a smaller step; it surfaces as
//                       a SolverError only when the integrator gives up.
//     UsageError        a library function called against its contract (wrong sizes, calls out
//                       of order, an option value it does not know); a bug of the caller, never
//                       the result of a model file.
//   io (io/input_error.hpp, io/output_error.hpp)
//     InputError        a problem with something the user gave (a model file, a run folder, an
//                       option), already formatted "FILE:LINE:COLUMN: KEY: what is wrong".
//     OutputError       a result that cannot be written (folder, permissions, disk full); the
//                       earlier version of the file is left as it was.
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

class RecoverableError : public SolverError {
 public:
  using SolverError::SolverError;
};

class UsageError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace dropgrid
