"""camctl sweep refuses a bad folder or scheduler at once: one line, exit 2, nothing written."""

import pytest
from typer.testing import CliRunner

from camctl.cli import app
from camctl.cli.sweep import sweep_args
from camctl.config import load_config
from camctl.errors import ConfigError

runner = CliRunner()

# A one-cell grid of short standing trials: any trial it started would be quick.
QUICK = [
    "controller=stand",
    "push.start_s=0.3",
    "sim.duration_s=0.8",
    "--axis",
    "robot.foot_scale=1",
]


def _contents(root):
    """Every path under root with its bytes (None for a folder or a link to nothing)."""
    return {
        path.relative_to(root): path.read_bytes() if path.is_file() else None
        for path in sorted(root.rglob("*"))
    }


def _refused(tmp_path, args, message):
    """The sweep ends with one error line holding message, exit 2, and tmp_path unchanged."""
    before = _contents(tmp_path)
    result = runner.invoke(app, ["sweep", *QUICK, "-q", *args])
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.exit_code == 2, result.output
    assert len(lines) == 1 and lines[0].startswith("camctl: error: "), result.stderr
    assert message in lines[0]
    assert _contents(tmp_path) == before


def test_an_out_name_too_long_is_refused(tmp_path):
    _refused(
        tmp_path, ["--out", str(tmp_path / ("x" * 300))], "cannot write it (File name too long)"
    )


def test_a_dangling_symbolic_link_as_out_is_refused(tmp_path):
    (tmp_path / "out").symlink_to(tmp_path / "missing")
    _refused(tmp_path, ["--out", str(tmp_path / "out")], "is a symbolic link to")
    assert not (tmp_path / "missing").exists()


def test_a_folder_with_trials_but_no_config_is_refused(tmp_path):
    (tmp_path / "trials.csv").write_text("cell,force_n,round,probes,survived\nx,1.0,0,1,True\n")
    _refused(tmp_path, ["--out", str(tmp_path)], "holds a trials.csv but no config.yaml")


@pytest.mark.parametrize(
    ("meta", "message"),
    [
        ("{not json", "its meta.json cannot be read as JSON"),
        ("[1, 2]", "its meta.json is not a sweep's"),
        ('{"earlier_runs": 3}', "its meta.json is not a sweep's"),
    ],
)
def test_a_junk_meta_json_is_refused_before_anything_is_written(tmp_path, meta, message):
    (tmp_path / "meta.json").write_text(meta)
    _refused(tmp_path, ["--out", str(tmp_path)], message)


@pytest.mark.parametrize(
    ("address", "problem"),
    [
        ("foo", "no scheme in 'foo'"),
        ("http://x:1", "scheme 'http' is not a Dask network scheme"),
        ("inproc://x/1/2", "scheme 'inproc' is not a Dask network scheme"),
        ("tcp://", "no host in 'tcp://'"),
        ("tcp://head", "no port in 'tcp://head'"),
        ("tcp://head:0", "a port outside 1..65535"),
        ("tcp://head:65536", "a port outside 1..65535"),
        ("tcp://head:http", "a port outside 1..65535"),
        ("tcp://[::1:8786", "a host that does not parse"),
        ("tcp://head:8786/x", "more than host:port"),
    ],
)
def test_a_malformed_scheduler_is_refused_naming_the_form(tmp_path, address, problem):
    out = ["--out", str(tmp_path / "sweep")]
    _refused(tmp_path, ["--executor", "dask", "--scheduler", address, *out], problem)
    with pytest.raises(ConfigError, match=r"^sweep\.scheduler: .*give tcp://host:port"):
        load_config(sweep_args([], None, ["dask"], [address]))


@pytest.mark.parametrize(
    "address", ["tcp://head:8786", "tls://10.0.0.1:8786", "ws://[::1]:8786", "wss://h:443"]
)
def test_a_scheduler_address_dask_can_connect_to_is_accepted(address):
    assert load_config(sweep_args([], None, ["dask"], [address])).sweep.scheduler == address


@pytest.mark.parametrize(
    "args",
    [
        ["--scheduler", "tcp://head:8786", "--executor", "local"],
        ["--scheduler", "tcp://head:8786"],  # the executor's default is local
        ["sweep.scheduler=tcp://head:8786", "sweep.executor=local"],
    ],
)
def test_a_scheduler_for_the_local_executor_is_refused(tmp_path, args):
    out = ["--out", str(tmp_path / "sweep")]
    _refused(tmp_path, [*args, *out], "sweep.scheduler: is for sweep.executor=dask")


def test_jobs_given_twice_is_refused(tmp_path):
    out = ["--out", str(tmp_path / "sweep")]
    _refused(tmp_path, ["--jobs", "2", "--jobs", "3", *out], "--jobs: given 2 times; give it once")
