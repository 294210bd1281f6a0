#pragma once
// Interfaces of an elastic body (joints, force elements): the rigid motion of a node set per unit modal
// coordinate, fitted by mass-weighted least squares (the rigid part of the set's modal displacement):
//   min over t, theta of  sum_k m_k |H_k - t - theta x (rho_k - c)|^2,  c = the set's centre of mass,
// giving t = sum m_k H_k / sum m_k and (sum m_k (|d_k|^2 I - d_k d_k^T)) theta = sum m_k d_k x H_k,
// d_k = rho_k - c, one column per mode. A set of one node (or nodes on one line) has no rotation.
#include <span>
#include <string>

#include <Eigen/Core>

#include "core/mbs/elastic_body.h"
#include "core/mbs/multibody_tree.h"

namespace railflex::mbs {

// Throws InputError (location `name`) for an empty set or a node index out of range.
ElasticInterface fitInterface(const ElasticBodyData& body, std::span<const int> nodes, const std::string& name);

// The node nearest to a body point.
int nearestNode(const ElasticBodyData& body, const Eigen::Vector3d& point_body);

}  // namespace railflex::mbs
