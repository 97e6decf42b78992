# Provenance, the Snakemake internals of this workflow: every job's code input and fingerprint,
# and the results checked against this config and code before the DAG is built. Included right
# after common.smk: the rules read code() and job_params() from here; the check runs later,
# when Snakemake sets up its DAG, with every rule parsed. Snakemake's own records
# (.snakemake/metadata) decide a rerun only while they exist and only for what they record;
# here every job the targets need is compared with its manifest (<results folder>/provenance/:
# fingerprint, size and SHA-256 of each output), so a result made from other values or code,
# one whose job left no manifest, and one that lost or changed bytes is rebuilt with all its
# sibling outputs, with or without .snakemake/. Files copied to another clone at another path
# keep their manifests, so nothing reruns there (their mtimes are aligned once they are found
# current: check_results).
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

# ---------------------------------------------------------------- code inputs
SRC = Path(workflow.basedir) / "src" / "maglev_bridge"
SCRIPTS = Path(workflow.basedir) / "workflow" / "scripts"


def code(script, *extra):
    """A rule's code input: its adapter ``workflow/scripts/{script}.py``, the other Python
    files ``extra`` it runs (the paper's notebook), and every ``maglev_bridge`` module they
    import, directly or not (``provenance.closure``), so a change to the code that runs reruns
    the rule, and only then."""
    files = [SCRIPTS / f"{script}.py", *(Path(workflow.basedir) / e for e in extra)]
    found = {f for path in files for f in prov.closure(path, SRC.parent)}
    return [str(f.relative_to(workflow.basedir)) for f in (*files, *sorted(found))]


def figure_code(name, script="figure"):
    """Code input of the figure ``name``, drawn by adapter ``script``, plus the registry entry's
    data and plot modules (imported by name when it is drawn) and theirs."""
    return code(script, *(f"src/maglev_bridge/report/{m}.py" for m in FIGURE_SPECS[name].modules()))


# ---------------------------------------------------------------- provenance of every job
PARAMS = {}  # rule name -> its params as declared (values or functions of the wildcards)


def _evaluate(value, wildcards):
    return prov.canonical(value(Wildcards(fromdict=wildcards)) if callable(value) else value)


def _derived(value):
    """A declared param as a function of (wildcards, input): Snakemake's params trigger skips
    such derived params, so only the job's fingerprint (which digests their canonical form)
    decides a rerun, and the job gets the value as declared (its key order kept)."""
    if callable(value):
        return lambda wildcards, input: value(wildcards)
    return lambda wildcards, input: value


def job_params(rule_name, **params):
    """A rule's params as declared, plus ``fingerprint``, the job's fingerprint: its params in
    canonical form (keys sorted, floats as Python writes them) and its inputs' fingerprints,
    digested (``maglev_bridge.pipeline.provenance``). The fingerprint is the one param Snakemake
    compares, so a value set to what it was, or a merge that reorders keys, reruns nothing, and
    anything upstream that changes reruns the job. ``provenance`` adds the fingerprints its
    inputs must carry (checked by the job)."""
    PARAMS[rule_name] = params

    def provenance(wildcards, input):
        return job_provenance(rule_name, tuple(sorted(wildcards.items())))

    def fingerprint(wildcards):
        return job_provenance(rule_name, tuple(sorted(wildcards.items())))["fingerprint"]

    out = {key: _derived(value) for key, value in params.items()}
    return out | {"fingerprint": fingerprint, "provenance": provenance}


def manifest(rule_name, *wildcards):
    """Output ``manifest``: where a job of the rule writes its provenance."""
    return prov.manifest_path(rule_name, {w: f"{{{w}}}" for w in wildcards}, RESULTS)


@functools.cache
def _producer(path):
    """The rule that makes ``path`` (None for a source file)."""
    return next((r for r in workflow.rules if r.name in PARAMS and r.is_producer(path)), None)


CODE_DIRS = (SRC, SCRIPTS)  # Python whose comments do not execute (the paper's are its text)


@functools.cache
def _source_digest(path):
    """A source file's fingerprint: its bytes' digest, a module's without comments."""
    if not Path(path).is_file():
        return "missing"
    if path.endswith(".py") and any(Path(path).resolve().is_relative_to(d.resolve())
                                    for d in CODE_DIRS):
        return prov.code_digest(path)
    return prov.file_digest(path)


@functools.cache
def input_jobs(rule_name, wildcard_items):
    """The inputs of the job of ``rule_name`` with these wildcards, each as (path, the rule
    that makes it or None for a source file, that job's wildcards as sorted items); the
    cache-only inputs left out."""
    made_by = workflow.get_rule(rule_name)
    out = []
    for f in map(str, made_by.expand_input(dict(wildcard_items))[0]):
        if f in CACHE_ONLY:  # warms a cache; what it computes is in the code inputs already
            continue
        maker = _producer(f)
        items = tuple(sorted(maker.get_wildcards(f).items())) if maker is not None else ()
        out.append((f, maker.name if maker is not None else None, items))
    return tuple(out)


@functools.cache
def job_provenance(rule_name, wildcard_items):
    """Fingerprint of the job of ``rule_name`` with these wildcards (its params and its
    inputs' fingerprints, recursively; a source file's is its content digest) and, per input,
    the fingerprint and manifest it must have. Computed from the config and the sources
    alone, before any job runs."""
    inputs = {}
    for f, maker, items in input_jobs(rule_name, wildcard_items):
        if maker is None:
            inputs[f] = {"fingerprint": _source_digest(f)}
        else:
            inputs[f] = {
                "fingerprint": job_provenance(maker, items)["fingerprint"],
                "manifest": prov.manifest_path(maker, dict(items), RESULTS),
            }
    params = {k: _evaluate(v, dict(wildcard_items)) for k, v in PARAMS[rule_name].items()}
    fp = prov.fingerprint(rule_name, params, {p: v["fingerprint"] for p, v in inputs.items()})
    return prov.canonical({"fingerprint": fp, "inputs": inputs})



# ---------------------------------------------------------------- the check before the DAG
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
