// SPDX-License-Identifier: MIT
#include "sim/io/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sim::io {

OutputFile::OutputFile(const std::filesystem::path& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw OutputError(path.string() + ": cannot open for writing: " + std::strerror(errno));
  }
}

OutputFile::~OutputFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void OutputFile::fail(const char* what, int error) {
  if (failed_.empty()) failed_ = path_.string() + ": " + what + ": " + std::strerror(error);
  throw OutputError(failed_);
}

void OutputFile::write(std::string_view bytes) {
  if (!failed_.empty()) throw OutputError(failed_);
  if (file_ == nullptr) fail("cannot write", EBADF);
  if (bytes.empty()) return;
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    fail("cannot write", errno != 0 ? errno : EIO);
  bytes_ += bytes.size();
}

void OutputFile::write(std::span<const std::uint8_t> bytes) {
  write(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void OutputFile::close() {
  if (!failed_.empty()) throw OutputError(failed_);
  if (file_ == nullptr) return;
  errno = 0;
  const bool flushed = std::fflush(file_) == 0;
  const int flush_error = errno;
  std::FILE* f = file_;
  file_ = nullptr;
  errno = 0;
  const bool closed = std::fclose(f) == 0;
  if (!flushed) fail("cannot write", flush_error != 0 ? flush_error : EIO);
  if (!closed) fail("cannot close", errno != 0 ? errno : EIO);
}

void write_file(const std::filesystem::path& path, std::string_view bytes) {
  OutputFile f(path);
  f.write(bytes);
  f.close();
}

void write_file(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  write_file(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw OutputError(path.string() + ": is a directory");
    write_file(path, bytes);
    return;
  }
  // The pid keeps concurrent writers (shards sharing a directory) off each other's temporaries.
  std::filesystem::path tmp = path;
  tmp += ".tmp" + std::to_string(::getpid());
  try {
    write_file(tmp, bytes);
  } catch (const OutputError& e) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    // Name the file the user asked for; the temporary's name only confuses.
    std::string what = e.what();
    if (what.starts_with(tmp.string())) what = path.string() + what.substr(tmp.string().size());
    throw OutputError(what);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw OutputError(path.string() + ": cannot replace: " + ec.message());
  }
}

}  // namespace sim::io
