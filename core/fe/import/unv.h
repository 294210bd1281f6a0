#pragma once
// I-DEAS universal file (.unv): dataset 2411 (nodes, double precision), 2412 (elements: linear tetra 111,
// wedge 112, brick 115; every other type skipped with a count in `skipped`), 55 (data at nodes) and 2414
// (analysis data at nodes), both read when they hold real normal-mode displacements (analysis type 2),
// with the frequency of each mode; 2467 (and the older 2477/2452/2435) permanent groups: their node
// entities become node sets named after the group (upper case). Other datasets are skipped. Streamed; errors name file
// and line.
#include <filesystem>
#include <map>
#include <string>

#include <Eigen/Core>

#include "core/fe/mesh.h"

namespace railflex::fe::io {

struct UnvFile {
  Mesh mesh;                       // node_ids = 2411 labels
  std::map<int, int> skipped;      // FE descriptor id -> element count skipped
  Eigen::MatrixXd modes;           // 3N x m, in the order of the file's mode numbers
  Eigen::VectorXd frequencies_hz;  // per mode
  std::vector<double> modal_mass;  // per mode, as the file states it (0 if not given)
  int other_datasets = 0;          // datasets skipped (units, groups, ...)
  int skipped_result_sets = 0;     // 55/2414 sets that are not real normal-mode displacements
  int reoriented = 0;              // elements whose node order was mirrored
};

UnvFile readUnv(const std::filesystem::path& file);

}  // namespace railflex::fe::io
