#pragma once
/// \file
/// The folder a command writes into (`-o`): checked, created and locked before any work,
/// and cleaned of what an earlier, killed process left (README, "What lc3sim guarantees").

#include <string>

namespace lc3sim::batch {

/// The names a batch folder keeps for itself (summary.csv, summary.md, statistics.csv,
/// statistics.md, batch.json).
bool IsReservedOutputName(const std::string& name);

/// Removes the batch files (summary.csv, summary.md, statistics.*, batch.json) of an earlier
/// batch in `dir` (OutputFolder has checked that they are lc3sim's), when a batch starts:
/// one killed before it writes its own then leaves none, instead of the earlier batch's
/// summary over its runs, and `check` and `merge` refuse the folder.
void RemoveEarlierBatchFiles(const std::string& dir);

/// Holds `-o` for a command's lifetime. The constructor checks the path (not empty, not a
/// file), creates the folder, takes its lock (`.lc3sim.lock`, so a second lc3sim writing
/// into the same folder stops at once instead of orphaning the first one's runs) and
/// removes the temporary files (`*.lc3sim-tmp.<pid>`, at most three folders deep) that a
/// process killed mid-write left, and no other file. Throws
/// InputError(dir, 0, "-o", problem). The destructor releases the lock.
class OutputFolder {
 public:
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Temporary files removed when the folder was taken.
  int stale_files_removed() const { return stale_files_removed_; }

 private:
  int lock_fd_ = -1;
  int stale_files_removed_ = 0;
};

/// What an output file holds: an existing file at its path is replaced only when it holds
/// the same kind (an earlier figure or timing), never a trace, a batch's file or the user's.
enum class OutputKind { kPng, kJson };

/// Checks, before any work, that `path` can be written: its parent is (or can be created
/// as) a writable folder, `path` is not a folder, and a file already there is of `kind`.
/// Throws InputError(path, 0, `option`).
void RequireWritableFile(const std::string& path, const std::string& option, OutputKind kind);

}  // namespace lc3sim::batch
