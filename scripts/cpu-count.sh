#!/usr/bin/env bash
# Prints the number of CPUs this process may really use: nproc, capped by a cgroup v2
# CPU quota (containers often show every host core to nproc but allow only a few).
n=$(nproc)
if [ -r /sys/fs/cgroup/cpu.max ]; then
  read -r quota period < /sys/fs/cgroup/cpu.max
  if [ "$quota" != "max" ] && [ -n "$period" ] && [ "$period" -gt 0 ]; then
    q=$(( (quota + period - 1) / period ))
    [ "$q" -lt "$n" ] && n=$q
  fi
fi
[ "$n" -lt 1 ] && n=1
echo "$n"
