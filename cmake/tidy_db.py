"""Compilation database for clang-tidy (cmake/check.sh, stage "static").

Reads BUILD/compile_commands.json of the release build and writes OUT/compile_commands.json
with every translation unit of auvlos's library, simulator and apps, and the public headers
checked once: all core headers in one TU, all simulator headers in another (instead of the
header check's one TU per header, which would parse Eigen once per header). The Catch2
tests are left out: they cost most of the time and are held to -Werror in two builds and
to cppcheck. The entries are ordered by the time each one took to compile in BUILD (from its
.ninja_log), longest first, so that run-clang-tidy's workers do not end on the heaviest TU.
Usage: python3 cmake/tidy_db.py SOURCE BUILD OUT
"""
import json
import os
import re
import sys


def compile_times(build):
    """Object file -> last recorded compile time in ms, from BUILD/.ninja_log (empty if none)."""
    times = {}
    try:
        with open(os.path.join(build, ".ninja_log")) as f:
            for line in f:
                fields = line.rstrip("\n").split("\t")
                if len(fields) >= 4 and fields[0].isdigit():
                    times[fields[3]] = int(fields[1]) - int(fields[0])
    except OSError:
        pass
    return times


def object_of(entry):
    match = re.search(r" -o (\S+)", entry["command"])
    return match.group(1) if match else ""


def main(source, build, out):
    with open(os.path.join(build, "compile_commands.json")) as f:
        db = json.load(f)
    os.makedirs(out, exist_ok=True)
    kept, groups, header_tus = [], {}, set()
    for entry in db:
        path = entry["file"]
        if "/header_check/" in path:
            kind = "sim" if "header_check_sim" in entry["command"] else "core"
            groups.setdefault(kind, []).append(entry)
        elif "/Unity/" in path:
            continue  # a test executable's unity TU (tests are left out, see above)
        elif not os.path.relpath(path, source).startswith("tests" + os.sep):
            kept.append(entry)
    for kind, entries in sorted(groups.items()):
        includes = []
        for e in entries:
            with open(e["file"]) as f:
                for line in f:
                    if line.startswith("#include") and line not in includes:
                        includes.append(line)
        tu = os.path.abspath(os.path.join(out, "all_%s_headers.cpp" % kind))
        with open(tu, "w") as f:
            f.writelines(includes)
        first = entries[0]
        command = first["command"].replace(first["file"], tu)
        command = re.sub(r" -o \S+", " -o %s.o" % tu, command)
        kept.append({"directory": first["directory"], "command": command, "file": tu})
        header_tus.add(tu)
    times = compile_times(build)
    # The header TUs have no build time of their own: they cost about what their biggest
    # header check costs, so they go by the longest of those.
    header_time = max([times.get(object_of(e), 0) for g in groups.values() for e in g] or [0])

    def cost(entry):
        return times.get(object_of(entry), header_time if entry["file"] in header_tus else 0)

    kept.sort(key=cost, reverse=True)
    with open(os.path.join(out, "compile_commands.json"), "w") as f:
        json.dump(kept, f, indent=1)
    print("tidy_db: %d translation units" % len(kept))


if __name__ == "__main__":
    main(os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3])
