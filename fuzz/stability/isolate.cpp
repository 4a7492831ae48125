#include "stability/isolate.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace vo::stability {

namespace {

void write_all(int fd, const std::string& s) {
    std::size_t done = 0;
    while (done < s.size()) {
        ssize_t n = ::write(fd, s.data() + done, s.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        done += static_cast<std::size_t>(n);
    }
}

// The child's message: a tag ('K' result, 'E' exception) and the text.
std::string tagged(char tag, const std::string& text) {
    std::string msg(1, tag);
    msg.append(text);
    return msg;
}

[[noreturn]] void child_main(const std::function<std::string()>& fn, int out_fd, int err_fd,
                             int timeout_s) {
    ::alarm(static_cast<unsigned>(timeout_s));
    ::dup2(err_fd, 2);
    std::string msg;
    try {
        msg = tagged('K', fn());
    } catch (const std::exception& e) {
        msg = tagged('E', e.what());
    } catch (...) {
        msg = tagged('E', "unknown exception");
    }
    write_all(out_fd, msg);
    ::_exit(0);
}

// Reads both pipes until both are closed (poll, so that neither can fill up and block the child).
void drain(int out_fd, int err_fd, std::string& out, std::string& err) {
    pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
    std::string* sinks[2] = {&out, &err};
    int open = 2;
    char buf[65536];
    while (open > 0) {
        if (::poll(fds, 2, -1) < 0) {
            if (errno == EINTR) continue;
            return;
        }
        for (int k = 0; k < 2; ++k) {
            if (fds[k].fd < 0 || fds[k].revents == 0) continue;
            ssize_t n = ::read(fds[k].fd, buf, sizeof buf);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                fds[k].fd = -1, --open;
                continue;
            }
            sinks[k]->append(buf, static_cast<std::size_t>(n));
        }
    }
}

std::string last_line(const std::string& s) {
    std::size_t end = s.find_last_not_of("\n");
    if (end == std::string::npos) return "";
    std::size_t begin = s.rfind('\n', end);
    return s.substr(begin == std::string::npos ? 0 : begin + 1,
                    end + 1 - (begin == std::string::npos ? 0 : begin + 1));
}

IsolatedRun from_message(const std::string& msg) {
    IsolatedRun r;
    if (!msg.empty() && msg[0] == 'K')
        r.ok = true, r.payload = msg.substr(1);
    else if (!msg.empty() && msg[0] == 'E')
        r.error = "exception: " + msg.substr(1);
    else
        r.error = "no result from the child process";
    return r;
}

} // namespace

IsolatedRun run_isolated(const std::function<std::string()>& fn, bool isolate, int timeout_s) {
    if (!isolate) {
        try {
            return from_message(tagged('K', fn()));
        } catch (const std::exception& e) {
            return from_message(tagged('E', e.what()));
        }
    }
    int out_pipe[2], err_pipe[2];
    if (::pipe(out_pipe) != 0) return {false, "", "pipe failed"};
    if (::pipe(err_pipe) != 0) {
        ::close(out_pipe[0]), ::close(out_pipe[1]);
        return {false, "", "pipe failed"};
    }
    std::fflush(nullptr);
    pid_t pid = ::fork();
    if (pid == 0) {
        ::close(out_pipe[0]), ::close(err_pipe[0]);
        child_main(fn, out_pipe[1], err_pipe[1], timeout_s);
    }
    ::close(out_pipe[1]), ::close(err_pipe[1]);
    std::string out, err;
    if (pid > 0) drain(out_pipe[0], err_pipe[0], out, err);
    ::close(out_pipe[0]), ::close(err_pipe[0]);
    if (pid < 0) return {false, "", "fork failed"};
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status)) {
        int sig = WTERMSIG(status);
        if (sig == SIGALRM) return {false, "", "timeout after " + std::to_string(timeout_s) + " s"};
        std::string line = last_line(err);
        return {false, "",
                "crash (signal " + std::to_string(sig) + ")" + (line.empty() ? "" : ": " + line)};
    }
    return from_message(out);
}

} // namespace vo::stability
