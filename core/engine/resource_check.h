#pragma once
// What a run will need, checked before it starts (issue 15 item 5, docs/reliability.md "Resource limits"):
// the memory of the elastic track's section against the memory the machine has available (MemAvailable of
// /proc/meminfo), and the size of the result file against the room in its folder. A scenario that would
// need more is refused up front with the estimate, instead of being killed by the kernel or filling the disk.
#include <cstdint>
#include <filesystem>

#include "core/base/error.h"

namespace railflex::model {
struct Scenario;
}

namespace railflex::engine {

class Model;

// Memory the kernel says can be had without swapping (MemAvailable), in bytes; 0 when unknown.
std::uintmax_t availableMemory();

// The memory a run of `scenario` needs, in bytes: a base of the program and its vehicle, and the elastic
// track section's DOFs at the rate measured on the elastic-track example (docs/reliability.md).
std::uintmax_t estimatedRunMemory(const model::Scenario& scenario);

// Adds an issue (at the field that drives the need) when the run needs more memory than `available`.
void checkRunMemory(const model::Scenario& scenario, std::uintmax_t available, IssueList& issues);

// The size of the result file of a complete run of `model`, in bytes: every sample of every channel and
// every deformation sample of the elastic track, uncompressed.
std::uintmax_t estimatedResultFileBytes(const Model& model);

// Throws SystemError naming the file (exit code 1, as a full disk during the run) when the result file would
// not fit into `room` bytes; the message names simulation.output_rate and end_time.
void checkResultFileRoom(const Model& model, const std::filesystem::path& result_file, std::uintmax_t room);

}  // namespace railflex::engine
