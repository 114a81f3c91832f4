// SPDX-License-Identifier: LGPL-3.0-or-later
#include "fe/LinearStaticSolver.hpp"

#include "element/ReferenceElement.hpp"
#include "fe/ActiveConditions.hpp"
#include "fe/ElementLoads.hpp"
#include "fe/ElementStiffness.hpp"
#include "fe/LinearElasticMaterial.hpp"
#include "util/SolidError.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <cmath>
#include <map>
#include <sstream>
#include <utility>

namespace couplet::solid::fe {

LinearStaticSolver::LinearStaticSolver(const model::Model &model) : _model(model), _dofs(model) {}

StaticSolution LinearStaticSolver::solve(std::size_t step) const
{
  if (step >= _model.steps.size()) {
    throw SolidError("step " + std::to_string(step + 1) + " does not exist: the deck has " +
                     std::to_string(_model.steps.size()) +
                     " *STEP block(s); add\n*STEP\n*STATIC\n...\n*END STEP");
  }
  const model::Step &theStep = _model.steps[step];
  if (theStep.procedure != model::Procedure::Static || theStep.nlgeom) {
    throw SolidError(theStep.where, "the linear static solver handles *STATIC steps without "
                                    "NLGEOM only; remove NLGEOM or use *STATIC");
  }
  const int n = _dofs.size();
  const std::vector<const model::Material *> materials = elementMaterials(_model);

  // 1. Element stiffness matrices into triplets.
  std::vector<Eigen::Triplet<double>> triplets;
  std::size_t reserve = 0;
  for (const model::Element &e : _model.elements) {
    reserve += 9 * e.nodes.size() * e.nodes.size();
  }
  triplets.reserve(reserve);
  for (std::size_t i = 0; i < _model.elements.size(); ++i) {
    const model::Element &e = _model.elements[i];
    const LinearElasticMaterial material = LinearElasticMaterial::of(*materials[i]);
    const Eigen::MatrixXd Ke = ElementStiffness::compute({e.type, e.id}, elementCoordinates(_model, e),
                                                         material.elasticity());
    const std::vector<int> edofs = _dofs.elementDofs(e);
    for (std::size_t a = 0; a < edofs.size(); ++a) {
      for (std::size_t b = 0; b < edofs.size(); ++b) {
        triplets.emplace_back(edofs[a], edofs[b], Ke(static_cast<Eigen::Index>(a),
                                                     static_cast<Eigen::Index>(b)));
      }
    }
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(triplets.begin(), triplets.end());
  triplets = {};

  // 2. Load vector.
  const ActiveConditions active = ActiveConditions::of(_model, _dofs, step);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  for (const auto &[dof, value] : active.concentrated) {
    f(dof) += value;
  }
  auto scatter = [&](const model::Element &e, const Eigen::VectorXd &fe) {
    const std::vector<int> edofs = _dofs.elementDofs(e);
    for (std::size_t a = 0; a < edofs.size(); ++a) {
      f(edofs[a]) += fe(static_cast<Eigen::Index>(a));
    }
  };
  for (const auto &[key, p] : active.pressure) {
    const model::Element &e = _model.elements[_model.elementIndex.at(key.first)];
    scatter(e, ElementLoads::pressure({e.type, e.id}, key.second, elementCoordinates(_model, e), p));
  }
  for (const auto &[id, load] : active.gravity) {
    const std::size_t i = _model.elementIndex.at(id);
    const model::Element &e = _model.elements[i];
    const model::Material &material = *materials[i];
    if (!material.density) {
      throw SolidError(load.first->where,
                       "*DLOAD, GRAV acts on element " + std::to_string(id) +
                           " whose *MATERIAL, NAME=" + material.name +
                           " has no *DENSITY; add after *ELASTIC, e.g.\n*DENSITY\n7.85e-9");
    }
    scatter(e, ElementLoads::bodyForce({e.type, e.id}, elementCoordinates(_model, e),
                                       *material.density * load.second));
  }

  // 3. Eliminate the prescribed dofs: K_ff u_f = f_f - K_fp u_p.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  std::vector<int> freeIndex(static_cast<std::size_t>(n), -1);
  std::vector<int> freeDofs;
  for (const auto &[dof, value] : active.prescribed) {
    u(dof) = value;
  }
  for (int d = 0; d < n; ++d) {
    if (active.prescribed.count(d) == 0) {
      freeIndex[static_cast<std::size_t>(d)] = static_cast<int>(freeDofs.size());
      freeDofs.push_back(d);
    }
  }
  const Eigen::Index nf = static_cast<Eigen::Index>(freeDofs.size());
  if (nf > 0) {
    const Eigen::VectorXd rhsFull = f - K * u;
    std::vector<Eigen::Triplet<double>> kff;
    kff.reserve(static_cast<std::size_t>(K.nonZeros()));
    for (int col = 0; col < n; ++col) {
      const int jc = freeIndex[static_cast<std::size_t>(col)];
      if (jc < 0) {
        continue;
      }
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
        const int ir = freeIndex[static_cast<std::size_t>(it.row())];
        if (ir >= 0) {
          kff.emplace_back(ir, jc, it.value());
        }
      }
    }
    Eigen::SparseMatrix<double> Kff(nf, nf);
    Kff.setFromTriplets(kff.begin(), kff.end());
    Eigen::VectorXd rhs(nf);
    for (Eigen::Index i = 0; i < nf; ++i) {
      rhs(i) = rhsFull(freeDofs[static_cast<std::size_t>(i)]);
    }

    // 4. Factorise. Eigen only reports an exactly zero pivot; a rigid-body mode shows
    // as a pivot that is round-off small against its diagonal entry, so check that too
    // and name the dof where it appears.
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Kff);
    int badDof = -1;
    const Eigen::VectorXd diag = Kff.diagonal();
    if (ldlt.info() != Eigen::Success) {
      // An exactly zero pivot: most often a node that no element connects.
      Eigen::Index i = 0;
      while (i + 1 < nf && diag(i) > 0.0) {
        ++i;
      }
      badDof = freeDofs[static_cast<std::size_t>(i)];
    } else {
      const Eigen::VectorXd D = ldlt.vectorD();
      const auto &pinv = ldlt.permutationPinv().indices();
      for (Eigen::Index k = 0; k < nf; ++k) {
        const Eigen::Index i = pinv(k);
        if (!(D(k) > 1.0e-11 * std::abs(diag(i)))) {
          badDof = freeDofs[static_cast<std::size_t>(i)];
          break;
        }
      }
    }
    if (badDof >= 0) {
      throw SolidError(theStep.where,
                       "the stiffness matrix is singular: the model is not fixed against "
                       "rigid-body motion (the factorisation broke down at " +
                           _dofs.describe(badDof) +
                           "); add *BOUNDARY conditions that hold every part in all three "
                           "directions and against rotation, e.g.\n*BOUNDARY\nFIXED, 1, 3\n"
                           "and check that every node belongs to an element");
    }
    const Eigen::VectorXd uf = ldlt.solve(rhs);
    for (Eigen::Index i = 0; i < nf; ++i) {
      u(freeDofs[static_cast<std::size_t>(i)]) = uf(i);
    }
  }

  StaticSolution solution;
  solution.reaction = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd r = K * u - f;
  for (const auto &[dof, value] : active.prescribed) {
    solution.reaction(dof) = r(dof);
  }
  solution.displacement = std::move(u);
  return solution;
}

} // namespace couplet::solid::fe
