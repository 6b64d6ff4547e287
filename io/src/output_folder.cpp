#include "fsmc/io/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "fsmc/core/errors.hpp"
#include "output_paths.hpp"
#include "result_manifest.hpp"
#include "whole_file_writer.hpp"

namespace fsmc::io {

namespace {

namespace fs = std::filesystem;
using detail::contains_path;
using detail::folder_of;
using detail::quoted_path;
using detail::resolved;

//! "out/study/" and "out/study/." are "out/study": the name the staging folder is made from.
fs::path normal_target(const fs::path& target) {
  fs::path p = target.lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();
  return p;
}


//! A process that has ended but not been reaped (a zombie: its parent was killed too, and the
//! container's PID 1 may never reap it) is dead for our purpose, though kill(pid, 0) finds it.
bool process_alive(long pid) {
  if (pid <= 0 || pid != static_cast<pid_t>(pid)) return false;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  const auto name_end = line.rfind(')');  // "pid (name) state ...": the name may hold spaces
  return name_end == std::string::npos || name_end + 2 >= line.size() ||
         (line[name_end + 2] != 'Z' && line[name_end + 2] != 'X');
}

//! `<prefix><PID>` or `<prefix><PID>-...`: the PID, else 0.
long pid_in_name(std::string_view name, std::string_view prefix) {
  if (name.substr(0, prefix.size()) != prefix) return 0;
  long pid = 0;
  std::size_t i = prefix.size();
  for (; i < name.size() && name[i] >= '0' && name[i] <= '9' && pid < 100'000'000; ++i) pid = 10 * pid + (name[i] - '0');
  if (i == prefix.size() || (i < name.size() && name[i] != '-')) return 0;
  return pid;
}

//! The refusals of the policy, checked before anything is touched.
void check_target_folder(const fs::path& target, std::span<const fs::path> inputs, const std::string& option) {
  const std::string name = option + " " + quoted_path(target);
  auto refuse = [&](const std::string& why) {
    throw InputError(name + ": " + why + "; nothing was written");
  };
  const fs::path where = resolved(target);
  if (where == where.root_path()) refuse("is the root folder");
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0' && contains_path(where, resolved(home)))
    refuse(where == resolved(home) ? "is the home folder" : "holds the home folder");
  std::error_code error;
  const fs::path cwd = fs::current_path(error);
  if (!error && contains_path(where, resolved(cwd)))
    refuse(where == resolved(cwd) ? "is the current folder" : "contains the current folder");
  for (const fs::path& input : inputs) {
    if (input.empty()) continue;
    const fs::path in = resolved(input);
    const fs::path holder = fs::is_directory(in) ? in : in.parent_path();
    if (contains_path(where, holder)) refuse("holds the input " + quoted_path(input) + " of this run");
  }
  const fs::file_status status = fs::symlink_status(target, error);
  if (error || status.type() == fs::file_type::not_found) return;
  if (status.type() == fs::file_type::symlink) refuse("is a symbolic link (give the folder it points to)");
  if (status.type() != fs::file_type::directory) refuse("is a file, not a folder");
  struct stat self {}, parent {};
  if (::stat(target.c_str(), &self) == 0 && ::stat(folder_of(target).c_str(), &parent) == 0 && self.st_dev != parent.st_dev)
    refuse("is a mount point");
  const std::optional<detail::Manifest> manifest = detail::read_manifest(target);
  if (!manifest) {
    const bool empty = fs::is_empty(target, error);
    if (error) refuse("cannot be read: " + error.message());
    if (!empty)
      refuse("exists and was not written by fuzzysmc (it has no " + std::string(output_marker) +
             " file); choose a new folder, or empty this one");
    return;
  }
  if (!manifest->lists_files)
    refuse("was written by an older fuzzysmc whose " + std::string(output_marker) +
           " does not list its files, so they cannot be told from yours; remove the folder yourself or choose another");
  if (const std::vector<std::string> unlisted = detail::unlisted_entries(target); !unlisted.empty())
    refuse("holds " + detail::some_names(unlisted) + ", which fuzzysmc did not write (its " + std::string(output_marker) +
           " does not list " + (unlisted.size() == 1 ? "it" : "them") + "); move " +
           (unlisted.size() == 1 ? "it" : "them") + " away or choose another folder");
}

//! `<target>.fuzzysmc-<what>-<PID>`, with `-2`, `-3`, ... when that name is taken: a visible name
//! beside the target that no clean-up of fuzzysmc's ever removes.
fs::path kept_name(const fs::path& target, std::string_view what) {
  const std::string base = target.filename().string() + ".fuzzysmc-" + std::string(what) + "-" + std::to_string(::getpid());
  const fs::path beside = target.parent_path();  // empty for a name in the current folder
  fs::path name = beside / base;
  std::error_code ignored;
  for (int n = 2; fs::exists(fs::symlink_status(name, ignored)); ++n) name = beside / (base + "-" + std::to_string(n));
  return name;
}

//! Moves `folder`, which holds what fuzzysmc did not write, to a kept name beside the target,
//! and says so on stderr (`how`: how those files came to be there).
void keep_aside(const fs::path& folder, const fs::path& target, const std::string& how) {
  const fs::path kept = kept_name(target, "kept");
  if (::rename(folder.c_str(), kept.c_str()) == 0)
    std::cerr << "fuzzysmc: note: " << quoted_path(kept) << " holds files that " << how << "; they were kept\n";
}

std::string staging_prefix(const fs::path& target) { return "." + target.filename().string() + ".fuzzysmc-staging-"; }
std::string old_prefix(const fs::path& target) { return "." + target.filename().string() + ".fuzzysmc-old-"; }

//! What a killed run left beside the target, cleared under the lock: the old set a killed
//! two-rename publish had moved aside goes back to the target when the target is missing;
//! otherwise what its marker lists is removed (a staging folder, or an old set after the
//! exchange). Whatever it does not list (a file a user put at the target while that run wrote)
//! is moved to a visible name, and the run says where.
void clear_left_behind(const fs::path& target) {
  std::error_code error;
  std::vector<fs::path> left;
  for (const auto& entry : fs::directory_iterator(folder_of(target), error)) {
    const std::string name = entry.path().filename().string();
    if (pid_in_name(name, staging_prefix(target)) != 0 || pid_in_name(name, old_prefix(target)) != 0)
      left.push_back(entry.path());
  }
  for (const fs::path& folder : left) {
    std::error_code ignored;
    const bool old_set = pid_in_name(folder.filename().string(), old_prefix(target)) != 0;
    if (old_set && !fs::exists(fs::symlink_status(target, ignored)) && ::rename(folder.c_str(), target.c_str()) == 0) continue;
    if (!detail::remove_listed(folder))
      keep_aside(folder, target, "a killed run into " + quoted_path(target) + " found there and fuzzysmc did not write");
  }
}

}  // namespace

void detail::write_whole_file(const fs::path& file, std::string_view content, const fs::path& named,
                              FileSync sync) {
  const auto fail = [&](int error) {
    throw OutputError(named.string() + ": cannot write the file (" + std::strerror(error) + ")");
  };
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(errno);
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      fail(error);
    }
    done += static_cast<std::size_t>(n);
  }
  // fsync: a crash after the rename must not leave an empty or partial file under the final name.
  if (sync == FileSync::durable && ::fsync(fd) != 0 && errno != EINVAL) {
    const int error = errno;
    ::close(fd);
    fail(error);
  }
  if (::close(fd) != 0) fail(errno);
}

void remove_stale_entries(const fs::path& folder, std::string_view prefix) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const long pid = pid_in_name(entry.path().filename().string(), prefix);
    if (pid == 0 || process_alive(pid)) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

OutputFolder::OutputFolder(fs::path target, std::span<const fs::path> inputs, std::string option)
    : target_(normal_target(target)) {
  if (target.empty()) throw InputError(option + ": expected a folder name, got ''");
  check_target_folder(target_, inputs, option);

  // The parents that do not exist yet are created now and removed again if nothing is published.
  const fs::path parent = folder_of(target_);
  for (fs::path p = parent; !p.empty() && !fs::exists(fs::symlink_status(p)); p = p.parent_path())
    created_parents_.insert(created_parents_.begin(), p);
  try {
    set_up(parent, option);
  } catch (...) {
    release();
    throw;
  }
}

void OutputFolder::set_up(const fs::path& parent, const std::string& option) {
  std::error_code error;
  fs::create_directories(parent, error);
  if (error) throw OutputError(parent.string() + ": cannot create the folder: " + error.message());

  // flock on a file beside the target; the file is removed when done, so the lock taken must be
  // on the file that is still at that name (another run may have removed the one we opened).
  lock_file_ = parent / ("." + target_.filename().string() + ".fuzzysmc-lock");
  while (true) {
    lock_fd_ = ::open(lock_file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0)
      throw OutputError(lock_file_.string() + ": cannot create the lock file: " + std::strerror(errno));
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      char holder[32] = {};
      const ssize_t n = ::pread(lock_fd_, holder, sizeof holder - 1, 0);
      ::close(lock_fd_);
      lock_fd_ = -1;
      std::string pid(holder, n > 0 ? static_cast<std::size_t>(n) : 0);
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      throw InputError(option + " " + quoted_path(target_) + ": another fuzzysmc run" +
                       (pid.empty() ? "" : " (pid " + pid + ")") +
                       " is writing this folder; wait for it to end or choose another folder");
    }
    struct stat opened {}, named {};
    if (::fstat(lock_fd_, &opened) == 0 && ::stat(lock_file_.c_str(), &named) == 0 && opened.st_ino == named.st_ino &&
        opened.st_dev == named.st_dev)
      break;
    ::close(lock_fd_);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0) {
    // The PID only improves the message of a second run; the lock holds without it.
  }

  // Every run into this target holds the lock while its staging folder exists, so under the lock
  // each one there is what a killed run left, whatever its PID (which may have been reused).
  clear_left_behind(target_);
  staging_ = parent / (staging_prefix(target_) + std::to_string(::getpid()));
  fs::create_directory(staging_, error);
  if (error) throw OutputError(staging_.string() + ": cannot create the folder: " + error.message());
  // The marker comes first and lists each file before it is written, so that whatever a kill
  // leaves in the staging folder is listed for the next run's clean-up.
  detail::write_whole_file(staging_ / output_marker, detail::manifest_header(), target_ / output_marker,
                           detail::FileSync::scratch);
}

OutputFolder::~OutputFolder() { release(); }

void OutputFolder::release() noexcept {
  std::error_code ignored;
  if (!staging_.empty()) detail::remove_listed(staging_);
  if (lock_fd_ >= 0) {
    ::unlink(lock_file_.c_str());
    ::close(lock_fd_);
  }
  if (!published_)
    for (auto p = created_parents_.rbegin(); p != created_parents_.rend(); ++p) fs::remove(*p, ignored);  // if empty
  staging_.clear();
  lock_fd_ = -1;
}

void OutputFolder::write(const fs::path& relative, std::string_view content) {
  const std::string name = relative.lexically_normal().generic_string();
  if (!detail::is_clean_relative(name) || name == output_marker)
    throw std::logic_error("OutputFolder::write: '" + relative.string() + "' is not a file inside the folder");
  if (written_.insert(name).second) detail::append_to_manifest(staging_, name, target_ / relative);
  const fs::path file = staging_ / relative;
  std::error_code error;
  fs::create_directories(file.parent_path(), error);
  detail::write_whole_file(file, content, target_ / relative);
}

void OutputFolder::publish() {
  // The marker's lines were appended unsynced; the files themselves were fsynced when written.
  if (const int fd = ::open((staging_ / output_marker).c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  const auto cannot = [&](int error) {
    return std::runtime_error(target_.string() + ": cannot move the output into place: " + std::strerror(error));
  };
  std::error_code ignored;
  if (!fs::exists(fs::symlink_status(target_, ignored))) {
    // RENAME_NOREPLACE: a folder made at the target since the start is not replaced, even empty;
    // it is exchanged below and judged like any old set.
    int moved = ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE);
    if (moved != 0 && (errno == EINVAL || errno == ENOSYS) && !fs::exists(fs::symlink_status(target_, ignored)))
      moved = ::rename(staging_.c_str(), target_.c_str());  // a file system without the flag
    if (moved == 0) {
      published_ = true;
      staging_.clear();
      return;
    }
    if (errno != EEXIST && errno != ENOTEMPTY) throw cannot(errno);
  }
  bool exchanged = true;
  fs::path old = staging_;  // after the exchange the staging name holds what was at the target
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS) throw cannot(errno);
    // A file system without the exchange: two renames. A kill between them leaves the old set
    // under `.NAME.fuzzysmc-old-PID`, which the next run puts back (clear_left_behind).
    exchanged = false;
    old = folder_of(target_) / (old_prefix(target_) + std::to_string(::getpid()));
    if (::rename(target_.c_str(), old.c_str()) != 0 || ::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int error = errno;
      if (!fs::exists(fs::symlink_status(target_, ignored))) fs::rename(old, target_, ignored);
      throw cannot(error);
    }
  }
  published_ = true;
  staging_.clear();
  retire(old, exchanged);
}

void OutputFolder::retire(const fs::path& old, bool exchanged) {
  // Nothing reaches `old` through the target's name any more, so what it holds now is all it
  // will hold: a run that finds there what no marker lists gives the target back untouched.
  if (const std::vector<std::string> unlisted = detail::unlisted_entries(old); !unlisted.empty()) {
    const fs::path kept = kept_name(target_, "unpublished");
    const bool restored = exchanged ? ::renameat2(AT_FDCWD, old.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0 &&
                                          ::rename(old.c_str(), kept.c_str()) == 0
                                    : ::rename(target_.c_str(), kept.c_str()) == 0 && ::rename(old.c_str(), target_.c_str()) == 0;
    const std::string found = quoted_path(target_) + ": " + detail::some_names(unlisted) +
                              " appeared there while this run wrote it, and a run removes only what fuzzysmc wrote: ";
    if (restored)
      throw OutputError(found + quoted_path(target_) + " is as it was; the new result is in " + quoted_path(kept));
    throw OutputError(found + "the new result is in " + quoted_path(target_) + ", what was there in " + quoted_path(old));
  }
  if (!detail::remove_listed(old))  // something arrived through a descriptor held open inside it
    keep_aside(old, target_, "arrived in the old " + quoted_path(target_) + " while it was replaced");
}

}  // namespace fsmc::io
