# Kills a process at the moment one of its threads holds a mutex that lives
# in a shared-memory file, to reproduce a crash inside a Fast DDS lock
# (docs/security.md, "Known limits"):
#   KIL_TARGET=fast_datasharing [KIL_ENTITY=0.0.2.4] \
#     gdb -q -p PID -batch -x tools/gdb/kill_in_lock.py
# KIL_TARGET: part of the file's name (fast_datasharing: a data-sharing
# segment, fastrtps_port: an SHM transport port); KIL_ENTITY: how the name
# ends (a reader's entity id). x86-64 only: the mutex is the first argument.
import os

import gdb

target = os.environ.get("KIL_TARGET", "fast_datasharing")
entity = os.environ.get("KIL_ENTITY", "")
pid = gdb.selected_inferior().pid
hit = {"file": None}


def shared_file_of(addr):
    with open("/proc/%d/maps" % pid) as maps:
        for line in maps:
            parts = line.split()
            if len(parts) >= 6 and target in parts[5] and parts[5].endswith(entity):
                lo, hi = [int(x, 16) for x in parts[0].split("-")]
                if lo <= addr < hi:
                    return parts[5]
    return None


class LockBreakpoint(gdb.Breakpoint):
    def stop(self):
        hit["file"] = shared_file_of(int(gdb.parse_and_eval("$rdi")))
        return hit["file"] is not None


gdb.execute("set pagination off")
gdb.execute("set confirm off")
for fn in ("pthread_mutex_lock", "pthread_mutex_timedlock"):
    LockBreakpoint(fn)
for attempt in range(1000):
    gdb.execute("continue")
    gdb.execute("finish")
    if int(gdb.parse_and_eval("$rax")) == 0:  # the lock is taken
        print("kill_in_lock: %d holds a lock in %s; killed" % (pid, hit["file"]))
        os.kill(pid, 9)
        break
