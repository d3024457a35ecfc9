// Everything a run writes into its output directory (design §3):
//   history.csv   one row per converged increment (history quantities)
//   fields.h5/.xdmf  displacement, Cauchy stress, det F and the material state
//   summary.json  status, counts, wall time, version, residual histories and
//                 the resolved input
// Rank 0 writes; the other ranks take part in the collective reductions.
#pragma once

#include <memory>
#include <string>

#include "rhizo/output/FieldWriter.h"
#include "rhizo/output/History.h"
#include "rhizo/output/Json.h"
#include "rhizo/solver/Solver.h"

namespace rhizo {

class RunOutput {
public:
  /// Creates the output files in `directory`; with `restart` (a checkpoint
  /// written by save(), positioned at its output part), reopens those of the
  /// run to restart instead, as they were at the checkpoint.
  RunOutput(const Problem& problem, const Communicator& comm, const std::string& directory,
            ArchiveReader* restart = nullptr);
  /// What the output has written so far (rank 0; other ranks write nothing).
  void save(ArchiveWriter& ar) const;

  /// Writes the t = 0 field frame.
  void write_initial();
  /// Called by the solver after each converged increment.
  void on_increment(const IncrementReport& inc);
  /// Writes summary.json (always: completed or not).
  void finish(const RunReport& report);

  /// The value of every history quantity now (collective), in Model order.
  std::vector<double> history_values() const;

private:
  FieldFrame field_frame(int step, double time) const;

  const Problem& problem_;
  const Communicator& comm_;
  std::string directory_;
  std::unique_ptr<History> history_;
  std::unique_ptr<FieldWriter> fields_;
  std::vector<IncrementReport> increments_;  ///< for summary.json's increment_log
  int frames_ = 0;
  int last_field_increment_ = -1;
  IncrementReport last_;
};

}  // namespace rhizo
