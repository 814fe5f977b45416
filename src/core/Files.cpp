#include "wmrnav/core/Files.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "wmrnav/core/Error.h"

namespace fs = std::filesystem;

namespace wmrnav {

void requireRegularFile(const std::string& path) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) throw ParseError(path, "", "cannot open file (no such file)");
  if (fs::is_directory(st)) throw ParseError(path, "", "is a directory");
  if (!fs::is_regular_file(st))
    throw ParseError(path, "", "not a regular file (FIFO, socket or device); give a file");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputFileBytes)
    throw ParseError(path, "",
                     "file of " + std::to_string(size >> 20) + " MiB is above the " +
                         std::to_string(kMaxInputFileBytes >> 20) + " MiB input limit");
}

std::string readWholeFile(const std::string& path) {
  requireRegularFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "", "cannot open file");
  std::string data;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw ParseError(path, "", "cannot read file");
  data.resize(static_cast<std::size_t>(size));
  in.seekg(0, std::ios::beg);
  if (size > 0 && !in.read(data.data(), size)) throw ParseError(path, "", "cannot read file");
  return data;
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (!fs::exists(a, ec) || !fs::exists(b, ec)) return false;
  return fs::equivalent(a, b, ec) && !ec;
}

void checkOutputPath(const std::string& option, const std::string& output,
                     const std::vector<std::string>& inputs) {
  if (output.empty()) return;
  for (const auto& in : inputs)
    if (!in.empty() && sameFile(output, in))
      throw InvalidArgument(option + " '" + output + "' is an input file (" + in +
                            "); refusing to overwrite it");
  std::error_code ec;
  if (fs::is_directory(output, ec))
    throw InvalidArgument(option + " '" + output + "' is a directory, expected a file name");
  fs::path dir = fs::path(output).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    throw InvalidArgument(option + " '" + output + "': folder '" + dir.string() +
                          "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InvalidArgument(option + " '" + output + "': folder '" + dir.string() +
                          "' is not writable");
}

AtomicOutputFile::AtomicOutputFile(std::string path, std::ios::openmode mode)
    : path_(std::move(path)) {
  std::error_code ec;
  const auto st = fs::status(path_, ec);  // follows symlinks
  if (fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st)) {
    // A device or FIFO (/dev/stdout, /dev/null, /dev/full, a pipe) is written in place: renaming
    // a temporary onto it would replace the node itself (as root, /dev/full for every user).
    direct_ = true;
    out_.open(path_, (mode & ~std::ios::trunc) | std::ios::out);
    if (!out_) throw Error("cannot write " + path_);
    return;
  }
  // A symlink to a file: the temporary goes next to, and is renamed onto, the file it names
  // (renaming onto the link would replace the link with a plain file).
  std::string target = path_;
  if (fs::is_symlink(fs::symlink_status(path_, ec)) && fs::exists(st)) {
    const auto resolved = fs::canonical(path_, ec);
    if (!ec) target = resolved.string();
  }
  target_ = target;
  tmp_ = target + ".tmp." + std::to_string(::getpid());
  out_.open(tmp_, mode | std::ios::out | std::ios::trunc);
  if (!out_) throw Error("cannot write " + path_ + " (temporary " + tmp_ + ")");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_ && !direct_) {
    out_.close();
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void AtomicOutputFile::commit() {
  errno = 0;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (direct_) {
    const int err = errno;
    committed_ = true;
    if (!ok || out_.fail())
      throw Error("error writing " + path_ + (err ? std::string(": ") + std::strerror(err) : ""));
    return;
  }
  if (!ok || out_.fail()) {
    const int err = errno;
    std::error_code ec;
    fs::remove(tmp_, ec);
    committed_ = true;
    throw Error("error writing " + path_ + (err ? std::string(": ") + std::strerror(err) : "") +
                " (nothing written)");
  }
  std::error_code ec;
  fs::rename(tmp_, target_, ec);
  committed_ = true;
  if (ec) {
    fs::remove(tmp_, ec);
    throw Error("cannot rename the temporary onto " + path_ + ": " + ec.message());
  }
}

}  // namespace wmrnav
