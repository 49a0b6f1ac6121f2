#include "strip/fin_placement.hpp"

#include <map>

#include <Eigen/Eigenvalues>

namespace undertow::waves {

std::vector<Fin> fins_from_sections(const SlicedBody &body, double area, double lift_slope) {
    struct Sum {
        double volume = 0;
        Eigen::Vector3d moment = Eigen::Vector3d::Zero();
        Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
        Eigen::Vector2d point_sum = Eigen::Vector2d::Zero();
        double points = 0;
    };
    std::map<int, Sum> parts;
    for (const Section &s : body.sections)
        for (const Contour &c : s.contours) {
            if (!c.appendage) continue;
            Sum &p = parts[c.part];
            const double v = c.area * s.width;
            p.volume += v;
            p.moment += v * Eigen::Vector3d(s.x, c.centroid.x(), c.centroid.y());
            for (const auto &q : c.points) {
                const Eigen::Vector2d d = q - c.centroid;
                p.scatter += d * d.transpose();
                p.points += 1;
            }
        }
    std::vector<Fin> fins;
    for (const auto &[part, p] : parts) {
        if (p.volume <= 0) continue;
        Fin f;
        f.position = p.moment / p.volume;
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(p.scatter);
        const Eigen::Vector2d thin = eig.eigenvectors().col(0); // smallest spread
        f.normal = Eigen::Vector3d(0, thin.x(), thin.y()).normalized();
        f.area = area;
        f.lift_slope = lift_slope;
        fins.push_back(f);
    }
    return fins;
}

} // namespace undertow::waves
