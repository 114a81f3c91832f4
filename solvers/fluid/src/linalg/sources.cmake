# SPDX-License-Identifier: LGPL-3.0-or-later
# linalg: LDU matrices on plain addressing arrays (below mesh: includes util/ only), Krylov
# solvers (PCG, BiCGStab), preconditioners (Jacobi, DIC, DILU, aggregation AMG).
list(APPEND COUPLET_FLUID_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/AmgCoarsening.cpp
  ${CMAKE_CURRENT_LIST_DIR}/AmgPreconditioner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BiCgStabSolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DenseCoarseSolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CholeskyPreconditioner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DicPreconditioner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DiluPreconditioner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GaussSeidelSmoother.cpp
  ${CMAKE_CURRENT_LIST_DIR}/JacobiPreconditioner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/KrylovSolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/LduAddressing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/LduMatrix.cpp
  ${CMAKE_CURRENT_LIST_DIR}/LinearSolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PairAgglomeration.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PcgSolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SolverSettings.cpp)
