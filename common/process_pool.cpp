#include "common/process_pool.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace afsmc {

namespace {

// One worker process on a socket pair: it reads task indices (u64), answers each with a frame (u64 length,
// bytes), and exits at the end of its input. Sockets rather than pipes so that a write to a worker that
// died is an error (MSG_NOSIGNAL), not a SIGPIPE for the caller.
struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::size_t task = 0;  // the task in flight
  bool busy = false;
  std::string data;  // bytes of the current frame received so far
};

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

[[noreturn]] void worker_main(int fd, const std::function<std::string(std::size_t)>& task) {
  int code = 0;
  std::uint64_t i = 0;
  while (read_all(fd, &i, sizeof i)) {
    try {
      const std::string r = task(static_cast<std::size_t>(i));
      const std::uint64_t len = r.size();
      if (!write_all(fd, &len, sizeof len) || !write_all(fd, r.data(), r.size())) {
        code = 1;
        break;
      }
    } catch (...) {
      code = 1;
      break;
    }
  }
  ::_exit(code);  // no atexit handlers, no flushing of the parent's buffered streams
}

// A worker ready for tasks, or pid -1 when the socket pair or the fork failed. The child closes its copies
// of the other workers' sockets: held open there, they would hide a worker's end of input from it.
Worker start_worker(const std::function<std::string(std::size_t)>& task, const std::vector<Worker>& others) {
  Worker w;
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM, 0, fds) != 0) return w;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    for (const Worker& o : others)
      if (o.fd >= 0) ::close(o.fd);
    worker_main(fds[1], task);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    return w;
  }
  w.pid = pid;
  w.fd = fds[0];
  return w;
}

void stop_worker(Worker& w) {
  if (w.pid < 0) return;
  ::close(w.fd);  // end of the worker's input: it exits
  w.fd = -1;
  int status = 0;
  while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {}
  w.pid = -1;
}

// The whole frame, once it has arrived.
bool frame_complete(const std::string& data, std::string& out) {
  std::uint64_t len = 0;
  if (data.size() < sizeof len) return false;
  std::memcpy(&len, data.data(), sizeof len);
  if (data.size() < sizeof len + len) return false;
  out = data.substr(sizeof len, len);
  return true;
}

}  // namespace

int worker_count(int requested) {
  if (requested >= 1) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::vector<std::string> run_in_processes(std::size_t n, int workers,
                                          const std::function<std::string(std::size_t)>& task,
                                          const std::function<void(std::size_t)>& finished, PoolStats* stats) {
  std::vector<std::string> results(n);
  PoolStats local;
  PoolStats& st = stats ? *stats : local;
  auto run_here = [&](std::size_t i, std::size_t* count) {
    results[i] = task(i);
    if (count) ++*count;
    if (finished) finished(i);
  };
  if (workers <= 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) run_here(i, nullptr);
    return results;
  }
  std::vector<Worker> pool;
  for (int k = 0; k < workers && static_cast<std::size_t>(k) < n; ++k) {
    Worker w = start_worker(task, pool);
    if (w.pid > 0) pool.push_back(std::move(w));
  }
  std::size_t next = 0;
  auto assign = [&](Worker& w) {
    if (next >= n) return false;
    const std::uint64_t i = next;
    if (!write_all(w.fd, &i, sizeof i)) return false;
    w.task = next++;
    w.busy = true;
    w.data.clear();
    return true;
  };
  for (Worker& w : pool)
    if (!assign(w)) stop_worker(w);
  while (true) {
    std::vector<Worker*> busy;
    for (Worker& w : pool)
      if (w.busy) busy.push_back(&w);
    if (busy.empty()) break;
    std::vector<pollfd> polls;
    for (const Worker* w : busy) polls.push_back(pollfd{w->fd, POLLIN, 0});
    if (::poll(polls.data(), polls.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("run_in_processes: poll: ") + std::strerror(errno));
    }
    for (std::size_t k = 0; k < busy.size(); ++k) {
      if (!(polls[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = *busy[k];
      char buf[65536];
      const ssize_t r = ::read(w.fd, buf, sizeof buf);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) {  // the worker died with a task in flight: run it here, use the worker no more
        w.busy = false;
        stop_worker(w);
        run_here(w.task, &st.rerun_locally);
        continue;
      }
      w.data.append(buf, static_cast<std::size_t>(r));
      std::string out;
      if (!frame_complete(w.data, out)) continue;
      results[w.task] = std::move(out);
      ++st.in_children;
      w.busy = false;
      if (finished) finished(w.task);
      if (!assign(w)) stop_worker(w);
    }
  }
  for (Worker& w : pool) stop_worker(w);
  // Tasks no worker took (every fork failed, or every worker died): here.
  while (next < n) run_here(next++, &st.run_locally);
  return results;
}

void ByteReader::raw(void* p, std::size_t n) {
  if (b_.size() - pos_ < n) throw std::runtime_error("ByteReader: past the end of a task result");
  std::memcpy(p, b_.data() + pos_, n);
  pos_ += n;
}
std::uint64_t ByteReader::u64() {
  std::uint64_t v = 0;
  raw(&v, sizeof v);
  return v;
}
double ByteReader::f64() {
  double v = 0;
  raw(&v, sizeof v);
  return v;
}
std::string ByteReader::str() {
  const std::uint64_t n = u64();
  if (b_.size() - pos_ < n) throw std::runtime_error("ByteReader: past the end of a task result");
  std::string s = b_.substr(pos_, n);
  pos_ += n;
  return s;
}
std::vector<double> ByteReader::f64s() {
  const std::uint64_t n = u64();
  if ((b_.size() - pos_) / sizeof(double) < n) throw std::runtime_error("ByteReader: past the end of a task result");
  std::vector<double> v(n);
  for (double& x : v) x = f64();
  return v;
}

}  // namespace afsmc
