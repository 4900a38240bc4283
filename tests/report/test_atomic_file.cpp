/// @file
/// write_file_atomically: content in place, no temporary left behind, old content intact on
/// every failure we can provoke (also as root, where permission bits do not stop writes).
#include "report/atomic_file.hpp"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fs = std::filesystem;
using rotproof::write_file_atomically;

namespace {

// A fresh directory under the system temporary directory, removed with everything in it.
struct scratch_dir {
  fs::path path;
  scratch_dir() {
    std::string pattern = (fs::temp_directory_path() / "rotproof_atomic_XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~scratch_dir() {
    std::error_code ignored;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(path, ignored);
  }
  scratch_dir(const scratch_dir&) = delete;
  scratch_dir& operator=(const scratch_dir&) = delete;
};

// Sized read rather than istreambuf_iterator, which trips GCC 12's -Wnull-dereference.
std::string read(const fs::path& p) {
  std::string out(static_cast<std::size_t>(fs::file_size(p)), '\0');
  std::ifstream in(p, std::ios::binary);
  REQUIRE(in.read(out.data(), static_cast<std::streamsize>(out.size())));
  return out;
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& entry : fs::directory_iterator(dir)) out.insert(entry.path().filename().string());
  return out;
}

// Expects write_file_atomically to throw with the documented message prefix; returns the message.
std::string failure(const std::string& path, const std::string& content) {
  try {
    write_file_atomically(path, content);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  FAIL("write_file_atomically(" << path << ") did not throw");
  return {};
}

// Lowers the file-size limit so that write() fails part-way with EFBIG, whoever runs the test.
struct file_size_limit {
  rlimit saved{};
  void (*saved_handler)(int) = nullptr;
  explicit file_size_limit(rlim_t bytes) {
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
    saved_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lowered = saved;
    lowered.rlim_cur = bytes;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &lowered) == 0);
  }
  ~file_size_limit() {
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, saved_handler);
  }
  file_size_limit(const file_size_limit&) = delete;
  file_size_limit& operator=(const file_size_limit&) = delete;
};

}  // namespace

TEST_CASE("write_file_atomically: creates and replaces, leaving only the target", "[report][atomic]") {
  scratch_dir dir;
  const fs::path target = dir.path / "orientations.json";

  write_file_atomically(target.string(), "first\n");
  CHECK(read(target) == "first\n");
  CHECK(names_in(dir.path) == std::set<std::string>{"orientations.json"});

  write_file_atomically(target.string(), "second, longer content\n");
  CHECK(read(target) == "second, longer content\n");
  write_file_atomically(target.string(), "");
  CHECK(read(target).empty());
  CHECK(names_in(dir.path) == std::set<std::string>{"orientations.json"});

  const std::string big(1 << 20, 'x');
  write_file_atomically(target.string(), big);
  CHECK(read(target) == big);
}

TEST_CASE("write_file_atomically: content in pieces, more than one writev takes, empty ones among them", "[report][atomic]") {
  scratch_dir dir;
  const fs::path target = dir.path / "pieces.txt";
  // 3,000 pieces (IOV_MAX is 1,024 on Linux), every third empty, of growing sizes.
  std::vector<std::string> texts;
  std::string expected;
  for (int i = 0; i < 3000; ++i) {
    texts.push_back(i % 3 == 0 ? std::string() : std::to_string(i) + std::string(static_cast<std::size_t>(i % 97), '.') + "\n");
    expected += texts.back();
  }
  const std::vector<std::string_view> pieces(texts.begin(), texts.end());
  write_file_atomically(target.string(), pieces);
  CHECK(read(target) == expected);
  write_file_atomically(target.string(), std::vector<std::string_view>{});
  CHECK(read(target).empty());
  CHECK(names_in(dir.path) == std::set<std::string>{"pieces.txt"});
  // Straight to a descriptor, as standard output is written.
  const fs::path direct = dir.path / "direct.txt";
  const int fd = ::open(direct.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  REQUIRE(fd >= 0);
  CHECK(rotproof::write_pieces(fd, pieces) == 0);
  ::close(fd);
  CHECK(read(direct) == expected);
  // A descriptor that cannot be written gives its errno, not silence.
  CHECK(rotproof::write_pieces(-1, pieces) == EBADF);
}

TEST_CASE("write_file_atomically: the new file's mode follows the umask", "[report][atomic]") {
  scratch_dir dir;
  const fs::path target = dir.path / "report.md";
  const mode_t saved = ::umask(022);
  write_file_atomically(target.string(), "x");
  ::umask(027);
  const fs::path other = dir.path / "other.md";
  write_file_atomically(other.string(), "y");
  ::umask(saved);
  struct stat info {};
  REQUIRE(::stat(target.c_str(), &info) == 0);
  CHECK((info.st_mode & 0777) == 0644);
  REQUIRE(::stat(other.c_str(), &info) == 0);
  CHECK((info.st_mode & 0777) == 0640);
}

TEST_CASE("write_file_atomically: nonexistent directory throws and creates nothing", "[report][atomic]") {
  scratch_dir dir;
  const std::string target = (dir.path / "missing" / "out.csv").string();
  const std::string message = failure(target, "data");
  CHECK(message == "write_file_atomically(): " + target + ": No such file or directory");
  CHECK(names_in(dir.path).empty());
}

TEST_CASE("write_file_atomically: a failed rename removes the temporary file", "[report][atomic]") {
  // rename() of a file onto a non-empty directory fails for every user, root included.
  scratch_dir dir;
  const fs::path target = dir.path / "taken";
  fs::create_directory(target);
  write_file_atomically((target / "inside").string(), "kept");
  const std::string message = failure(target.string(), "data");
  CHECK(message.rfind("write_file_atomically(): " + target.string() + ": ", 0) == 0);
  CHECK(names_in(dir.path) == std::set<std::string>{"taken"});
  CHECK(read(target / "inside") == "kept");
}

TEST_CASE("write_file_atomically: a write that fails part-way keeps the old content", "[report][atomic]") {
  scratch_dir dir;
  const fs::path target = dir.path / "proofs.txt";
  write_file_atomically(target.string(), "old content\n");
  std::string message;
  {
    const file_size_limit limit(8);  // the first write() stores 8 bytes, the next one fails
    message = failure(target.string(), std::string(64, 'n'));
  }
  CHECK(message == "write_file_atomically(): " + target.string() + ": File too large");
  CHECK(read(target) == "old content\n");
  CHECK(names_in(dir.path) == std::set<std::string>{"proofs.txt"});
}

TEST_CASE("write_file_atomically: an unwritable directory keeps the old content", "[report][atomic]") {
  if (::geteuid() == 0) {
    WARN("running as root: permission bits do not stop root; the EFBIG and rename cases cover this path");
    return;
  }
  scratch_dir dir;
  const fs::path target = dir.path / "orientations.tex";
  write_file_atomically(target.string(), "old");
  fs::permissions(dir.path, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                  fs::perm_options::remove);
  const std::string message = failure(target.string(), "new");
  fs::permissions(dir.path, fs::perms::owner_write, fs::perm_options::add);
  CHECK(message == "write_file_atomically(): " + target.string() + ": Permission denied");
  CHECK(read(target) == "old");
  CHECK(names_in(dir.path) == std::set<std::string>{"orientations.tex"});
}

TEST_CASE("write_file_atomically: a device is written in place, never replaced", "[report][atomic]") {
  // Renaming a temporary file over /dev/null would turn it into a regular file for everyone.
  write_file_atomically("/dev/null", "discarded\n");
  struct stat info {};
  REQUIRE(::stat("/dev/null", &info) == 0);
  CHECK(S_ISCHR(info.st_mode));
}

TEST_CASE("write_file_atomically: through a symbolic link the target is replaced, the link kept", "[report][atomic]") {
  const fs::path dir = fs::temp_directory_path() / ("rotproof-link-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream(dir / "target.txt") << "old\n";
  }
  fs::create_symlink(dir / "target.txt", dir / "link.txt");
  write_file_atomically((dir / "link.txt").string(), "new\n");
  CHECK(fs::is_symlink(dir / "link.txt"));
  std::ifstream in(dir / "target.txt");
  std::string line;
  std::getline(in, line);
  CHECK(line == "new");
  CHECK_THROWS_WITH(write_file_atomically(dir.string(), "x"), Catch::Contains("Is a directory"));
  fs::remove_all(dir);
}
