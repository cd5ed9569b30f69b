"""The cohort that workflow/Snakefile runs: the manifest read into per-organ fit tasks grouped
by subject, and OUT/summary.csv written from what the tasks left in their folders.

Manifest: a CSV file with the header `subject,case` or `subject,case,organ`, one row per case.
`case` (relative to the manifest's folder, or absolute) is a fit case folder or JSON case file,
whose organ is named after its folder (as the app names it) or by `organ`; or a .plasticfit
project, all of whose organs are fitted unless `organ` names one. Each organ's results go to
OUT/<subject>/<organ folder>/; a subject's separated organs to OUT/<subject>/separated/.
"""
import csv
import json
import os
import subprocess
from dataclasses import dataclass, field

SEPARATED = "separated"
SUMMARY = "summary.csv"
SUMMARY_COLUMNS = ["subject", "organ", "status", "reason", "icp_mean_mm", "icp_max_mm",
                   "landmarks_mean_mm", "landmarks_max_mm", "seconds", "separation", "folder"]


class ManifestError(Exception):
    """A manifest that cannot be run; the message names the file and line."""


@dataclass
class Task:
    subject: str
    organ: str  # the organ's name
    folder: str  # OUT/<subject>/<folder>/
    case: str  # absolute: the case folder or JSON file, or the project
    project_organ: bool  # True: `case` is a project and `organ` one of its organs
    inputs: list  # the files the fit reads: a change reruns it
    line: int  # in the manifest


@dataclass
class Subject:
    name: str
    tasks: list = field(default_factory=list)
    bones: list = field(default_factory=list)  # fixed bone meshes of its projects

    def separates(self):
        """Overlap removal needs two organs, or one and a bone."""
        return len(self.tasks) >= 2 or (len(self.tasks) == 1 and bool(self.bones))


def _folder_name_problem(name):
    if not name:
        return "is empty"
    if name in (".", "..") or name.startswith("."):
        return "starts with a dot"
    if "/" in name or "\0" in name:
        return "contains '/'"
    return None


def _project_listing(cli, project, where):
    try:
        run = subprocess.run([cli, "organs", "--json", project], capture_output=True, text=True)
    except OSError as e:
        raise ManifestError(f"{where}: cannot run {cli}: {e.strerror}") from None
    if run.returncode != 0:
        raise ManifestError(f"{where}: {run.stderr.strip()}")
    return json.loads(run.stdout)


def _case_inputs(case):
    if os.path.isdir(case):
        return sorted(os.path.join(case, f) for f in os.listdir(case)
                      if os.path.isfile(os.path.join(case, f)))
    return [case]


def read_manifest(path, cli):
    """The subjects in manifest order, each with its tasks; raises ManifestError."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except (OSError, UnicodeDecodeError) as e:
        raise ManifestError(f"{path}: cannot read the manifest: {e}") from None
    header = [c.strip() for c in rows[0]] if rows else []
    if header not in (["subject", "case"], ["subject", "case", "organ"]):
        raise ManifestError(f"{path}:1: the header must be 'subject,case' or "
                            f"'subject,case,organ', not '{','.join(header)}'")
    base = os.path.dirname(os.path.abspath(path))
    subjects = {}
    seen = {}
    listings = {}
    for number, row in enumerate(rows[1:], start=2):
        where = f"{path}:{number}"
        if not any(c.strip() for c in row):
            continue
        if len(row) > len(header) or len(row) < 2:
            raise ManifestError(f"{where}: {len(row)} columns, the header has {len(header)}")
        subject, case = row[0].strip(), row[1].strip()
        organ = row[2].strip() if len(row) > 2 else ""
        problem = _folder_name_problem(subject)
        if problem or subject == SUMMARY:
            raise ManifestError(f"{where}: the subject '{subject}' cannot name a folder "
                                f"({problem or 'it is the summary file'})")
        case = os.path.normpath(os.path.join(base, case))
        if not os.path.exists(case):
            raise ManifestError(f"{where}: no such case or project: {case}")
        tasks = []
        if case.endswith(".plasticfit"):
            if case not in listings:
                listings[case] = _project_listing(cli, case, where)
            listing = listings[case]
            organs = listing["organs"]
            if organ:
                organs = [o for o in organs if o["name"] == organ]
                if not organs:
                    names = ", ".join(o["name"] for o in listing["organs"])
                    raise ManifestError(f"{where}: no organ '{organ}' in {case} (organs: {names})")
            tasks = [Task(subject, o["name"], o["folder"], case, True, o["inputs"], number)
                     for o in organs]
            bones = [b["mesh"] for b in listing["fixed_bones"]]
        else:
            name = organ or os.path.basename(case if os.path.isdir(case) else os.path.dirname(case))
            problem = _folder_name_problem(name)
            if problem:
                raise ManifestError(f"{where}: the organ '{name}' cannot name a folder "
                                    f"({problem}): name it in an organ column")
            tasks = [Task(subject, name, name, case, False, _case_inputs(case), number)]
            bones = []
        entry = subjects.setdefault(subject, Subject(subject))
        for task in tasks:
            if task.folder == SEPARATED:
                raise ManifestError(f"{where}: an organ of {subject} is called '{SEPARATED}', "
                                    "the name of its separated results: rename it")
            key = (subject, task.folder)
            if key in seen:
                raise ManifestError(f"{where}: {subject}'s organ '{task.organ}' is on line "
                                    f"{seen[key]} too")
            seen[key] = number
            entry.tasks.append(task)
        entry.bones += [b for b in bones if b not in entry.bones]
    if not subjects:
        raise ManifestError(f"{path}: the manifest names no case")
    return subjects


def _read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _last_outcome(fit_log):
    """fit.log's last line: how the fit ended (app/cli/fit_task.h), or None."""
    try:
        with open(fit_log, encoding="utf-8") as f:
            lines = [line for line in f if line.strip()]
    except OSError:
        return None
    try:
        outcome = json.loads(lines[-1]) if lines else None
    except ValueError:
        return None
    return outcome if isinstance(outcome, dict) and "status" in outcome else None


def _task_row(out, task):
    folder = os.path.join(out, task.subject, task.folder)
    row = {"subject": task.subject, "organ": task.organ, "folder": folder, "status": "not run"}
    report = _read_json(os.path.join(folder, "report.json"))
    outcome = _last_outcome(os.path.join(folder, "fit.log"))
    if report is not None and "status" in report:
        row["status"] = report["status"]
        if report["status"] != "finished":
            row["reason"] = report.get("stop_reason", "")
        row["seconds"] = report.get("total_seconds")
        for kind in ("icp", "landmarks"):
            errors = report.get("errors", {}).get(kind, {})
            if errors.get("count"):
                row[f"{kind}_mean_mm"] = errors.get("mean_after_mm")
                row[f"{kind}_max_mm"] = errors.get("max_after_mm")
    elif outcome is not None:
        row["status"] = outcome["status"]
        row["reason"] = outcome.get("error") or outcome.get("stop_reason", "")
        row["seconds"] = outcome.get("seconds")
        for kind in ("icp", "landmarks"):
            for stat in ("mean", "max"):
                row[f"{kind}_{stat}_mm"] = outcome.get(f"{kind}_{stat}_mm")
    return row


def _last_line(path):
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = [line.strip() for line in f if line.strip()]
    except OSError:
        return ""
    return lines[-1] if lines else ""


def separation_status(out, subject):
    if not subject.separates():
        return "nothing to separate"
    folder = os.path.join(out, subject.name, SEPARATED)
    report = _read_json(os.path.join(folder, "report.json"))
    if report is not None:
        return "separated" if report.get("separated") else "overlaps remain"
    log = os.path.join(folder, "task.log")
    return f"failed: {_last_line(log)}" if os.path.exists(log) else "not run"


def write_summary(subjects, out):
    """OUT/summary.csv, one row per task in manifest order, written atomically."""
    path = os.path.join(out, SUMMARY)
    os.makedirs(out, exist_ok=True)
    temporary = f"{path}.tmp-{os.getpid()}"
    with open(temporary, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=SUMMARY_COLUMNS, restval="")
        writer.writeheader()
        for subject in subjects.values():
            separation = separation_status(out, subject)
            for task in subject.tasks:
                row = _task_row(out, task)
                row["separation"] = separation
                writer.writerow({k: ("" if v is None else v) for k, v in row.items()})
        f.flush()
        os.fsync(f.fileno())
    os.replace(temporary, path)
    return path
