#include "result_manifest.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <stdexcept>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/output_folder.hpp"

namespace fsmc::io::detail {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view files_line = "files:";

std::vector<std::string> components_of(std::string_view relative) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= relative.size()) {
    const std::size_t end = std::min(relative.find('/', start), relative.size());
    parts.emplace_back(relative.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

//! An open folder descriptor, closed when it goes out of scope.
class FolderFd {
public:
  explicit FolderFd(int fd) noexcept : fd_(fd) {}
  ~FolderFd() {
    if (fd_ >= 0) ::close(fd_);
  }
  FolderFd(const FolderFd&) = delete;
  FolderFd& operator=(const FolderFd&) = delete;
  [[nodiscard]] int get() const noexcept { return fd_; }

private:
  int fd_;
};

constexpr int folder_flags = O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC;

//! The folder that holds the last of `parts` below `root`, walked one component at a time without
//! following a link (a link put in place of a subfolder leads nowhere); -1 when there is none.
int open_holder(int root, const std::vector<std::string>& parts) {
  int fd = ::dup(root);
  for (std::size_t i = 0; fd >= 0 && i + 1 < parts.size(); ++i) {
    const int next = ::openat(fd, parts[i].c_str(), folder_flags);
    ::close(fd);
    fd = next;
  }
  return fd;
}

//! The folders that hold the listed files ("a/b/c.csv" gives "a" and "a/b").
std::set<std::string> folders_holding(const std::vector<std::string>& files) {
  std::set<std::string> holders;
  for (const std::string& file : files)
    for (auto slash = file.find('/'); slash != std::string::npos; slash = file.find('/', slash + 1))
      holders.insert(file.substr(0, slash));
  return holders;
}

bool is_regular_at(int folder, const std::string& name) {
  struct stat s {};
  return ::fstatat(folder, name.c_str(), &s, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(s.st_mode);
}

}  // namespace

std::string manifest_header() {
  return "This folder was written by fuzzysmc. A later run into it removes the files listed below and nothing "
         "else.\n" +
         std::string(files_line) + "\n";
}

bool is_clean_relative(std::string_view relative) {
  if (relative.empty() || relative.find('\n') != std::string_view::npos || relative.find('\r') != std::string_view::npos)
    return false;
  for (const std::string& part : components_of(relative))
    if (part.empty() || part == "." || part == "..") return false;
  return true;
}

void append_to_manifest(const fs::path& folder, const std::string& relative, const fs::path& named) {
  if (!is_clean_relative(relative)) throw std::logic_error("append_to_manifest: '" + relative + "' is not a clean name");
  const std::string line = relative + "\n";
  const int fd = ::open((folder / output_marker).c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  const bool written = fd >= 0 && ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  const int error = errno;
  if (fd >= 0) ::close(fd);
  if (!written) throw OutputError(named.string() + ": cannot write the file (" + std::strerror(error) + ")");
}

std::optional<Manifest> read_manifest(const fs::path& folder) {
  std::ifstream in(folder / output_marker);
  if (!in) return std::nullopt;
  Manifest m;
  std::string line;
  while (std::getline(in, line)) {
    if (!m.lists_files) {
      m.lists_files = line == files_line;
      continue;
    }
    if (is_clean_relative(line)) m.files.push_back(line);  // anything else cannot be a name we wrote
  }
  return m;
}

std::vector<std::string> unlisted_entries(const fs::path& folder) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(folder, error);
  if (error || status.type() == fs::file_type::not_found) return {};
  if (status.type() != fs::file_type::directory) return {folder.filename().string()};
  const std::optional<Manifest> manifest = read_manifest(folder);
  std::set<std::string> files, holders;
  if (manifest) {
    files.insert(manifest->files.begin(), manifest->files.end());
    holders = folders_holding(manifest->files);
  }
  std::vector<std::string> unlisted;
  for (auto it = fs::recursive_directory_iterator(folder, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    const std::string name = it->path().lexically_relative(folder).generic_string();
    const fs::file_type type = it->symlink_status(error).type();
    const bool accounted = (manifest && name == output_marker) ||
                           (type == fs::file_type::directory ? holders.contains(name)
                                                             : type == fs::file_type::regular && files.contains(name));
    if (accounted) continue;
    unlisted.push_back(name);
    if (type == fs::file_type::directory) it.disable_recursion_pending();  // the folder stands for what it holds
  }
  if (error) unlisted.push_back(folder.filename().string() + " (cannot be read: " + error.message() + ")");
  std::sort(unlisted.begin(), unlisted.end());
  return unlisted;
}

bool remove_listed(const fs::path& folder) {
  if (const std::optional<Manifest> manifest = read_manifest(folder); manifest) {
    const FolderFd root(::open(folder.c_str(), folder_flags));
    if (root.get() >= 0) {
      for (const std::string& file : manifest->files) {
        const std::vector<std::string> parts = components_of(file);
        const FolderFd holder(open_holder(root.get(), parts));
        if (holder.get() >= 0 && is_regular_at(holder.get(), parts.back())) ::unlinkat(holder.get(), parts.back().c_str(), 0);
      }
      // Deepest first; a folder that still holds something is left (rmdir refuses it).
      const std::set<std::string> holders = folders_holding(manifest->files);
      std::vector<std::string> deepest_first(holders.begin(), holders.end());
      std::sort(deepest_first.begin(), deepest_first.end(), [](const std::string& a, const std::string& b) {
        return std::count(a.begin(), a.end(), '/') > std::count(b.begin(), b.end(), '/');
      });
      for (const std::string& name : deepest_first) {
        const std::vector<std::string> parts = components_of(name);
        const FolderFd holder(open_holder(root.get(), parts));
        if (holder.get() >= 0) ::unlinkat(holder.get(), parts.back().c_str(), AT_REMOVEDIR);
      }
      if (is_regular_at(root.get(), std::string(output_marker))) ::unlinkat(root.get(), std::string(output_marker).c_str(), 0);
    }
  }
  return ::rmdir(folder.c_str()) == 0 || errno == ENOENT;
}

std::string some_names(const std::vector<std::string>& names) {
  constexpr std::size_t shown = 3;
  std::string text;
  constexpr std::size_t longest = 60;  // a user's file name is echoed, cut to keep the message one short line
  for (std::size_t i = 0; i < std::min(names.size(), shown); ++i) {
    const std::string& name = names[i];
    text += (i == 0 ? "" : i + 1 == std::min(names.size(), shown) && names.size() <= shown ? " and " : ", ") +
            (name.size() <= longest ? name : name.substr(0, longest - 3) + "...");
  }
  if (names.size() > shown) text += " and " + std::to_string(names.size() - shown) + " more";
  return text;
}

}  // namespace fsmc::io::detail
