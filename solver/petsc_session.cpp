// SPDX-License-Identifier: GPL-3.0-or-later
#include <dmumps_c.h>
#include <petscsys.h>

#include <stdexcept>
#include <string>

#include "solver/detail/linear_solver.hpp"
#include "solver/detail/parallel.hpp"
#include "solver/solver.hpp"

namespace tessera {

PetscSession::PetscSession(int* argc, char*** argv, const std::string& options) {
  if (PetscInitialize(argc, argv, nullptr, nullptr))
    throw std::runtime_error("PETSc failed to initialize");
  detail::note_processes();
  // Failures come back as codes that the solver handles (a failed solve is
  // a Newton failure, not a crash), so PETSc's own tracebacks are muted.
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  if (!options.empty() && PetscOptionsInsertString(nullptr, options.c_str()))
    throw InputError("solver.petsc_options: PETSc rejected '" + options + "'");
}

void check_linear_solver_options(const NewtonOptions& options) {
  // Both paths when the size chooses, since either may run.
  for (LinearMethod method : {LinearMethod::direct, LinearMethod::iterative}) {
    if (options.linear != LinearMethod::automatic && options.linear != method) continue;
    NewtonOptions one = options;
    one.linear = method;
    detail::LinearSolver trial(1, one);
  }
}

std::string solver_libraries() {
  return "PETSc " + std::to_string(PETSC_VERSION_MAJOR) + "." +
         std::to_string(PETSC_VERSION_MINOR) + "." + std::to_string(PETSC_VERSION_SUBMINOR) +
         ", MUMPS " + MUMPS_VERSION;
}

PetscSession::~PetscSession() {
  PetscFinalize();
}

}  // namespace tessera
