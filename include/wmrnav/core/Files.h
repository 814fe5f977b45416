// Safe file input and output shared by the loaders and the CLI: whole reads of regular files only
// (a FIFO would block forever), outputs that never replace an input, and reports written to a
// temporary name and renamed into place (an interrupted or failed write leaves no file that
// looks complete).
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace wmrnav {

/// Ceiling for one input file read whole (maps, scenes, configs): 1 GiB.
constexpr unsigned long long kMaxInputFileBytes = 1ULL << 30;

/// Throws ParseError(path, "", why) unless `path` names an existing regular file below
/// kMaxInputFileBytes ("is a directory", "not a regular file (FIFO, ...)", "cannot open file").
void requireRegularFile(const std::string& path);
/// The whole file (binary) after requireRegularFile. Throws ParseError when unreadable.
std::string readWholeFile(const std::string& path);

/// True when both paths name the same existing file (hard links and symlinks included).
bool sameFile(const std::string& a, const std::string& b);

/// Throws InvalidArgument when `output` (given by option `option`) is one of `inputs`, or when its
/// folder does not exist or is not writable. Called before any work starts.
void checkOutputPath(const std::string& option, const std::string& output,
                     const std::vector<std::string>& inputs);

/// Writes to "<path>.tmp.<pid>" and renames onto `path` in commit(); the destructor removes the
/// temporary when commit() was not reached (exception, write error, disk full). A symlink is
/// written through (the file it names is replaced); an existing device or FIFO (/dev/stdout,
/// /dev/full) is written in place, without a temporary, and a write error still throws.
class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path, std::ios::openmode mode = std::ios::out);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ofstream& stream() { return out_; }
  /// Flushes, checks the stream (throws Error "error writing FILE: ..." on failure, e.g. disk
  /// full, and removes the temporary) and renames the temporary onto the target.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, target_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
  bool direct_ = false;  ///< a device or FIFO, written in place
};

}  // namespace wmrnav
