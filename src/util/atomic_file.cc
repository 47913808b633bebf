// SPDX-License-Identifier: GPL-3.0-or-later
#include "glossa/util/atomic_file.h"

#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>

#include "glossa/util/error.h"

namespace glossa {

// Temporaries still being written, so that SIGINT, SIGTERM, SIGHUP and SIGPIPE (Ctrl-C, a job
// scheduler, a closed pipe) leave no hidden .NAME.tmpXXXXXX behind: the handler unlinks them
// (unlink is async-signal-safe) and dies of the signal as before. SIGKILL cannot be caught; a
// temporary may then remain, but the target is still complete or absent.
namespace {

constexpr int kTempSlots = 128;
constexpr std::size_t kTempPathMax = 4096;
char temp_paths[kTempSlots][kTempPathMax];
volatile std::sig_atomic_t temp_used[kTempSlots];
pid_t temp_owner[kTempSlots];  // a forked child does not clean up its parent's files
std::mutex temp_mutex;

extern "C" void remove_temporaries_and_die(int sig) {
  const pid_t self = ::getpid();
  for (int i = 0; i < kTempSlots; ++i)
    if (temp_used[i] && temp_owner[i] == self) ::unlink(temp_paths[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_cleanup_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;  // keep a caller's choice
      struct sigaction act {};
      act.sa_handler = remove_temporaries_and_die;
      sigemptyset(&act.sa_mask);
      ::sigaction(sig, &act, nullptr);
    }
  });
}

// Returns the slot, or -1 when every slot is taken (that temporary is then not cleaned up).
int register_temporary(const std::string& path) {
  if (path.size() >= kTempPathMax) return -1;
  install_cleanup_handlers();
  std::lock_guard<std::mutex> lock(temp_mutex);
  for (int i = 0; i < kTempSlots; ++i) {
    if (temp_used[i]) continue;
    std::memcpy(temp_paths[i], path.c_str(), path.size() + 1);
    temp_owner[i] = ::getpid();
    std::atomic_signal_fence(std::memory_order_release);  // the path is whole before the handler may see the slot
    temp_used[i] = 1;
    return i;
  }
  return -1;
}

void release_temporary(int& slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(temp_mutex);
  temp_used[slot] = 0;
  slot = -1;
}

}  // namespace

AtomicFile::AtomicFile(std::string path, bool binary) : path_(std::move(path)) {
  if (path_ == "-") {
    is_stdout_ = true;
    file_ = stdout;
    return;
  }
  // A device, a FIFO or a socket (/dev/null, /dev/stdout, a named pipe) is written as it is:
  // renaming a temporary over it would put a plain file in its place.
  if (struct stat st{}; ::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    direct_ = true;
    file_ = std::fopen(path_.c_str(), binary ? "wb" : "w");
    if (!file_) throw Error(path_, "", std::string("cannot open: ") + std::strerror(errno));
    return;
  }
  std::string dir = ".";
  std::string base = path_;
  if (auto slash = path_.rfind('/'); slash != std::string::npos) {
    dir = slash == 0 ? "/" : path_.substr(0, slash);
    base = path_.substr(slash + 1);
  }
  std::string tmpl = dir + "/." + base + ".tmpXXXXXX";
  // The cleanup signals wait while the temporary exists but is not yet registered: one that
  // came in between would leave it behind (a fast frame writer spends a fair share of its time
  // there). They are delivered when the mask is restored, and then find it registered.
  sigset_t cleanup, before;
  sigemptyset(&cleanup);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&cleanup, sig);
  ::pthread_sigmask(SIG_BLOCK, &cleanup, &before);
  int fd = mkstemp(tmpl.data());
  if (fd >= 0) {
    temp_ = tmpl;
    temp_slot_ = register_temporary(temp_);
  }
  const int mkstemp_errno = errno;
  ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
  if (fd < 0) throw Error(path_, "", std::string("cannot create: ") + std::strerror(mkstemp_errno));
  // mkstemp makes the file 0600; a finished output gets the usual 0666 less the umask.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  file_ = fdopen(fd, binary ? "wb" : "w");
  if (!file_) {
    ::close(fd);
    std::remove(temp_.c_str());
    throw Error(path_, "", std::string("cannot open: ") + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (is_stdout_ || committed_) return;
  if (direct_) {
    if (file_) std::fclose(file_);
    return;
  }
  if (file_) std::fclose(file_);
  std::remove(temp_.c_str());
  release_temporary(temp_slot_);
}

void AtomicFile::write(const void* data, std::size_t bytes) {
  if (bytes == 0 || failed_) return;
  if (std::fwrite(data, 1, bytes, file_) != bytes) failed_ = true;
}

void AtomicFile::commit() {
  if (committed_) return;
  if (std::fflush(file_) != 0) failed_ = true;
  if (is_stdout_) {
    committed_ = true;
    if (failed_) throw Error(path_, "", "write failed");
    return;
  }
  if (direct_) {
    committed_ = true;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (failed_ || !closed) throw Error(path_, "", "write failed");
    return;
  }
  int close_status = std::fclose(file_);
  file_ = nullptr;
  if (close_status != 0 || failed_) {
    std::remove(temp_.c_str());
    release_temporary(temp_slot_);
    throw Error(path_, "", "write failed");
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    int e = errno;
    std::remove(temp_.c_str());
    release_temporary(temp_slot_);
    throw Error(path_, "", std::string("cannot rename into place: ") + std::strerror(e));
  }
  committed_ = true;
  release_temporary(temp_slot_);
}

void write_file(const std::string& path, std::string_view bytes) {
  AtomicFile out(path);
  out.write(bytes);
  out.commit();
}

std::string read_file(const std::string& path) {
  std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) throw Error(path, "", std::string("cannot open: ") + std::strerror(errno));
  std::string data;
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  const int e = std::ferror(f) ? (errno ? errno : EIO) : 0;
  if (f != stdin) std::fclose(f);
  if (e) throw Error(path, "", std::string("cannot read: ") + std::strerror(e));
  return data;
}

}  // namespace glossa
