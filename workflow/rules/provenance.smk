# Results checked against this config and code before the DAG is built. Included last: it
# needs every rule. Snakemake's own records (.snakemake/metadata) decide a rerun only while
# they exist and only for what they record; here every job the targets need is compared with
# its manifest (<results folder>/provenance/: fingerprint, size and SHA-256 of each output), so a
# result made from other values or code, one whose job left no manifest, and one that lost or
# changed bytes is rebuilt with all its sibling outputs, with or without .snakemake/. Files
# copied to another clone at another path keep their manifests, so nothing reruns there (their
# mtimes are aligned once they are found current: check_results).
#
# The check runs when Snakemake sets up its DAG, the first point at which the targets are
# known (the settings are given to the workflow after the Snakefile is parsed); it adds the
# stale outputs to --forcerun, so a dry run lists them too. That set-up is Snakemake's private
# Workflow._prepare_dag: the version is guarded, and tests/workflow/test_stale.py replays each
# sequence it catches.
import snakemake as _snakemake
from snakemake.exceptions import WorkflowError
from snakemake.settings.enums import RerunTrigger

SNAKEMAKE_MAJOR = 9  # the Snakemake whose DAG set-up this hooks (pyproject pins it)
if int(_snakemake.__version__.split(".")[0]) != SNAKEMAKE_MAJOR or not hasattr(
        workflow, "_prepare_dag"):
    raise WorkflowError(
        f"maglev-bridge checks every result against its manifest when Snakemake sets up the "
        f"DAG (workflow/rules/provenance.smk), written for Snakemake {SNAKEMAKE_MAJOR}.x; this "
        f"is Snakemake {_snakemake.__version__}: install the pinned one (make setup)")

# The fingerprint digests every input's path and bytes, the params and the code that runs, so
# Snakemake's mtime, input and code triggers add only false reruns (a copy with new mtimes, a
# clone at another path); an explicit --rerun-triggers is kept as given.
FINGERPRINT_TRIGGERS = frozenset({RerunTrigger.PARAMS, RerunTrigger.SOFTWARE_ENV})


def _job(path):
    """(rule, sorted wildcard items) of the job that makes ``path``, None if no rule with a
    fingerprint does."""
    maker = _producer(os.path.relpath(path) if os.path.isabs(path) else os.path.normpath(path))
    if maker is None:
        return None
    return maker.name, tuple(sorted(maker.get_wildcards(os.path.normpath(path)).items()))


def requested_jobs(targets):
    """Every job with a fingerprint that ``targets`` (rule names or files) need, upstream
    included, as (rule, wildcard items), each after the jobs it reads from."""
    start = []
    for target in targets:
        if workflow.is_rule(target):
            made_by = workflow.get_rule(target)
            if made_by.has_wildcards():
                continue
            if made_by.name in PARAMS:
                start.append((made_by.name, ()))
            else:  # rule all: its inputs
                start.extend(filter(None, map(_job, map(str, made_by.expand_input({})[0]))))
        else:
            start.extend(filter(None, [_job(target)]))
    order, seen = [], set()

    def visit(job):  # depth-first, upstream first (the DAG is acyclic: Snakemake checked it)
        if job in seen:
            return
        seen.add(job)
        for path in map(str, workflow.get_rule(job[0]).expand_input(dict(job[1]))[0]):
            maker = _job(path)  # the cache-only inputs too: their jobs' mtimes count
            if maker is not None:
                visit(maker)
        order.append(job)

    for job in start:
        visit(job)
    return order


def _mtime_ns(path):
    try:
        return os.stat(path).st_mtime_ns
    except OSError:
        return None


def check_results(targets):
    """Output path -> why, for every output of each job that ``targets`` need whose results
    are not what this config and code make (``provenance.stale_job``). The outputs of a job
    found current (its fingerprint and every byte as its manifest says) and older than one of
    its inputs get that input's mtime, contents untouched: Snakemake reruns a job whose input
    is newer than its output, and a copy, a clone or a checkout sets new mtimes on files whose
    contents are what the results were made from."""
    digests = prov.DigestCache(results=RESULTS)
    stale = {}
    for rule_name, items in requested_jobs(targets):
        wildcards = dict(items)
        made_by = workflow.get_rule(rule_name)
        manifest_file = prov.manifest_path(rule_name, wildcards, RESULTS)
        outputs = [str(o) for o in made_by.expand_output(wildcards)[0]]
        expected = job_provenance(rule_name, items)
        why = prov.stale_job(
            expected["fingerprint"], manifest_file, [o for o in outputs if o != manifest_file],
            digests, {p: v["fingerprint"] for p, v in expected["inputs"].items()},
            {k: _evaluate(v, wildcards) for k, v in PARAMS[rule_name].items()})
        if why is not None:
            stale |= {o: why for o in outputs}
            continue
        inputs = [t for t in map(_mtime_ns, map(str, made_by.expand_input(wildcards)[0])) if t]
        newest = max(inputs, default=None)
        benchmark = made_by.expand_benchmark(wildcards)  # Snakemake counts it as an output
        for path in [*outputs, *([str(benchmark)] if benchmark else [])]:
            mtime = _mtime_ns(path)
            if newest is not None and mtime is not None and mtime < newest:
                os.utime(path, ns=(newest, newest))
    digests.save()
    return stale


_prepare_dag = workflow._prepare_dag


def _prepare_checked_dag(*args, **kwargs):
    settings = workflow.dag_settings
    if settings is not None and workflow.is_main_process:
        if settings.rerun_triggers == frozenset(RerunTrigger.all()):
            settings.rerun_triggers = FINGERPRINT_TRIGGERS
        targets = settings.targets or [workflow.default_target]
        if not settings.forceall and not settings.target_jobs:
            stale = check_results(targets)
            said = set()
            for path, why in stale.items():
                if why not in said:
                    said.add(why)
                    print(f"maglev-bridge: {path} and its job's other outputs to rebuild: "
                          f"{why}", file=sys.stderr)
            settings.forcerun = frozenset(settings.forcerun) | frozenset(stale)
    return _prepare_dag(*args, **kwargs)


workflow._prepare_dag = _prepare_checked_dag
