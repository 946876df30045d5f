"""Per-stage times of one pipeline run: a folder of wrappers, one per pam
tool, that log each call's wall, user and system seconds (bash's `time`)
to the file $PAM_STAGE_LOG names, the call named by the report it writes
(--json DIR/<stage>.json); scripts/adapt.mk runs them with BIN=that folder.
A wrapper is one bash process more per stage, whose CPU is not in the
stage's figures but is in a timing of the whole run, which is best timed
without them (docs/pipeline.md, "The processes make and its shells start",
has what they add). The workflow and the benchmarks
(bench/remesh, bench/coarsen) time the pipeline's stages this way."""

import os


def write_wrappers(bin_dir, folder, tools=None):
    """Wrappers in folder for tools (default: every executable of bin_dir)."""
    os.makedirs(folder, exist_ok=True)
    if tools is None:
        tools = sorted(t for t in os.listdir(bin_dir)
                       if os.path.isfile(os.path.join(bin_dir, t)) and os.access(os.path.join(bin_dir, t), os.X_OK))
    for tool in tools:
        real = os.path.join(os.path.abspath(bin_dir), tool)
        if not os.path.exists(real):
            continue
        path = os.path.join(folder, tool)
        with open(path + ".tmp", "w") as f:
            f.write('#!/bin/bash\nstage=%s\nargs=("$@")\n'
                    'for ((i = 0; i + 1 < ${#args[@]}; i++)); do\n'
                    '  if [ "${args[i]}" = --json ]; then stage=${args[i+1]##*/}; stage=${stage%%.json}; fi\n'
                    'done\n'
                    'exec 3>&2\nTIMEFORMAT="$stage %%3R %%3U %%3S"\n'
                    '{ time "%s" "$@" 2>&3 3>&- ; } 2>>"${PAM_STAGE_LOG:-/dev/null}"\n' % (tool, real))
        os.chmod(path + ".tmp", 0o755)
        os.replace(path + ".tmp", path)
    return folder


def stage_times(log):
    """[(stage, wall s, CPU s)] in the order the stages ran; a stage that ran
    again (refine after remesh-region) is named '<stage> #2'."""
    seen, stages = {}, []
    try:
        lines = open(log).read().splitlines()
    except OSError:
        return stages
    for line in lines:
        parts = line.split()
        if len(parts) != 4:
            continue
        stage = parts[0]
        seen[stage] = seen.get(stage, 0) + 1
        name = stage if seen[stage] == 1 else "%s #%d" % (stage, seen[stage])
        stages.append((name, float(parts[1]), round(float(parts[2]) + float(parts[3]), 3)))
    return stages
