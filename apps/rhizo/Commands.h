// The rhizo subcommands, one file each (apps/rhizo/<command>.cpp). Each takes
// the arguments after the command name and returns the process exit status:
// 0 done, 1 a step could not converge (results kept), 2 bad input, 3 internal
// error (design §3).
#pragma once

#include <string>
#include <vector>

namespace rhizo {
class Communicator;
}

namespace rhizo::app {

using Args = std::vector<std::string>;

int cmd_run(const Communicator& comm, const Args& args);
int cmd_check(const Communicator& comm, const Args& args);
int cmd_plugins(const Communicator& comm, const Args& args);
int cmd_describe(const Communicator& comm, const Args& args);
int cmd_bench(const Communicator& comm, const Args& args);
int cmd_point(const Communicator& comm, const Args& args);
int cmd_study(const Communicator& comm, const Args& args);

}  // namespace rhizo::app
