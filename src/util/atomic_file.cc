#include "glossa/util/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

#include "glossa/util/error.h"

namespace glossa {

AtomicFile::AtomicFile(std::string path, bool binary) : path_(std::move(path)) {
  if (path_ == "-") {
    is_stdout_ = true;
    file_ = stdout;
    return;
  }
  std::string dir = ".";
  std::string base = path_;
  if (auto slash = path_.rfind('/'); slash != std::string::npos) {
    dir = slash == 0 ? "/" : path_.substr(0, slash);
    base = path_.substr(slash + 1);
  }
  std::string tmpl = dir + "/." + base + ".tmpXXXXXX";
  int fd = mkstemp(tmpl.data());
  if (fd < 0) throw Error(path_, "", std::string("cannot create: ") + std::strerror(errno));
  temp_ = tmpl;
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
  if (file_) std::fclose(file_);
  std::remove(temp_.c_str());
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
  int close_status = std::fclose(file_);
  file_ = nullptr;
  if (close_status != 0 || failed_) {
    std::remove(temp_.c_str());
    throw Error(path_, "", "write failed");
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    int e = errno;
    std::remove(temp_.c_str());
    throw Error(path_, "", std::string("cannot rename into place: ") + std::strerror(e));
  }
  committed_ = true;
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
  bool bad = std::ferror(f);
  if (f != stdin) std::fclose(f);
  if (bad) throw Error(path, "", "read error");
  return data;
}

}  // namespace glossa
