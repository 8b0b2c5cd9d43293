"""docs/scale.md's cluster configurations, checked without a cluster: the Slurm job
script dask-jobqueue makes from the documented jobqueue.yaml, and the shape of the
documented Kubernetes DaskCluster."""

from __future__ import annotations

import pathlib
import re
import shlex

import pytest
import yaml

DOC = pathlib.Path(__file__).resolve().parents[3] / "docs" / "scale.md"


def _block(marker: str) -> dict:
    """The YAML block that follows ``<!-- marker -->`` in docs/scale.md."""
    text = DOC.read_text(encoding="utf-8")
    m = re.search(rf"<!-- {re.escape(marker)} -->\n```yaml\n(.*?)```", text, re.S)
    assert m, f"docs/scale.md has no yaml block after <!-- {marker} -->"
    return yaml.safe_load(m.group(1))


def test_the_documented_slurm_configuration_makes_single_threaded_workers():
    dask = pytest.importorskip("dask")  # a dependency
    jobqueue = pytest.importorskip("dask_jobqueue")  # the test extra
    config = _block("jobqueue.yaml")
    slurm = config["jobqueue"]["slurm"]
    # as from ~/.config/dask/jobqueue.yaml: these keys over dask-jobqueue's defaults
    with dask.config.set({f"jobqueue.slurm.{k}": v for k, v in slurm.items()}):
        cluster = jobqueue.SLURMCluster()
        try:
            script = cluster.job_script()
        finally:
            cluster.close()
    assert f"#SBATCH --cpus-per-task={slurm['cores']}" in script
    assert "#SBATCH --exclusive" in script
    assert "#SBATCH -p compute" in script
    for line in slurm["job-script-prologue"]:
        assert line in script
    command = next(line for line in script.splitlines() if "distributed.cli.dask_worker" in line)
    argv = shlex.split(command)
    assert argv[0] == "python"  # the activated environment's, not this test's interpreter
    assert argv[argv.index("--nthreads") + 1] == "1"  # 8 cores as 8 single-threaded workers
    assert argv[argv.index("--nworkers") + 1] == str(slurm["processes"])
    assert argv[argv.index("--death-timeout") + 1] == "120"
    # the scheduler it joins: the one dask-jobqueue started in this process
    assert argv[argv.index("distributed.cli.dask_worker") + 1].startswith("tcp://")


def test_the_documented_kubernetes_cluster_has_one_cpu_single_threaded_workers():
    spec = _block("daskcluster.yaml")
    assert spec["apiVersion"] == "kubernetes.dask.org/v1" and spec["kind"] == "DaskCluster"
    (worker,) = spec["spec"]["worker"]["spec"]["containers"]
    args = [str(a) for a in worker["args"]]
    assert args[:2] == ["dask", "worker"] and args[args.index("--nthreads") + 1] == "1"
    assert worker["resources"]["limits"]["cpu"] == "1"
    env = {e["name"]: e["value"] for e in worker["env"]}
    assert "XDG_CACHE_HOME" in env  # a warm cache in the image: no compile per pod
    (sched,) = spec["spec"]["scheduler"]["spec"]["containers"]
    assert [p["containerPort"] for p in sched["ports"]] == [8786]
    service = spec["spec"]["scheduler"]["service"]
    assert service["selector"]["dask.org/cluster-name"] == spec["metadata"]["name"]
