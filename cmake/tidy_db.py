"""Compilation database for clang-tidy (cmake/check.sh, stage "static").

Reads BUILD/compile_commands.json of the release build and writes OUT/compile_commands.json
with every translation unit of auvlos's library, simulator and apps, and the public headers
checked once: all core headers in one TU, all simulator headers in another (instead of the
header check's one TU per header, which would parse Eigen once per header). The Catch2
tests are left out: they cost most of the time and are held to -Werror in two builds and
to cppcheck. Usage: python3 cmake/tidy_db.py SOURCE BUILD OUT
"""
import json
import os
import re
import sys


def main(source, build, out):
    with open(os.path.join(build, "compile_commands.json")) as f:
        db = json.load(f)
    os.makedirs(out, exist_ok=True)
    kept, groups = [], {}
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
    with open(os.path.join(out, "compile_commands.json"), "w") as f:
        json.dump(kept, f, indent=1)
    print("tidy_db: %d translation units" % len(kept))


if __name__ == "__main__":
    main(os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3])
