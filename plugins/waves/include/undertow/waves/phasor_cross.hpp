// a × b of two complex amplitudes (phasors), as the algebra writes it.
// Eigen's cross() returns the complex conjugate of that for complex scalars
// (Eigen/src/Geometry/OrthoMethods.h), which is what a Hermitian geometry
// wants and what a product of two e^{iωt} amplitudes does not: a moment
// r × F or a displacement α × r taken with it has its phase mirrored.
#pragma once

#include <Eigen/Dense>

namespace undertow::waves {

inline Eigen::Vector3cd phasor_cross(const Eigen::Vector3cd &a, const Eigen::Vector3cd &b) {
    return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
            a.x() * b.y() - a.y() * b.x()};
}

} // namespace undertow::waves
