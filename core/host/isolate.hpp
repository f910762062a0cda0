// --isolated: a host in a private IPC world of its own (iceoryx 2.0.3 has fixed names: the
// broker's files in /dev/shm and its sockets and lock in /tmp), so hosts run side by side.
#pragma once

#include <sys/types.h>
#include <string>

namespace catsim::core {

/// where the machine's /tmp stays reachable from inside an isolated host
inline constexpr const char* kOuterTmp = "/dev/shm/.catsim-outer-tmp";

/// Enters new mount (and, without root, user) namespaces with a private tmpfs on /dev/shm
/// and on /tmp; the machine's /tmp stays reachable at kOuterTmp, and what /tmp held (but
/// sockets and locks) is bind-mounted into the private one. Throws catsim::Error in
/// one line where namespaces are not available. Call it while the process has one thread.
void isolate();

/// a path as an isolated host reaches it (after isolate()): /tmp/x -> kOuterTmp/x when x was
/// not in /tmp as the host started (else it is mounted in, and the path stays), others unchanged
std::string outsidePath(const std::string& path);

/// text for the user: kOuterTmp/x -> /tmp/x (what an isolated host's plugins say)
std::string insideText(std::string text);

/// joins the namespaces of an isolated host (catsim-topic --host PID); throws catsim::Error
/// in one line when PID is no isolated catsim-host or the namespaces cannot be joined
void joinHost(pid_t pid);

}  // namespace catsim::core
