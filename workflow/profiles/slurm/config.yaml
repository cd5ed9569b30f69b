# The cohort's fits and separations as Slurm jobs: snakemake ... --profile workflow/profiles/slurm
# Snakemake's generic cluster mode with a status command, not 7.21's own --slurm, which reads
# $USER (unset for root: KeyError), calls sacctmgr when an account is set (fails without
# slurmdbd) and counts a job that has left scontrol as finished. Each job asks for the threads,
# memory and time of its task's estimate (Snakefile: resources from `fit --estimate`); add
# --partition or --account to `cluster` for a site that needs them.
cluster: "sbatch --parsable --job-name=plasticfit-{rule} --cpus-per-task={threads} --mem={resources.mem_mb}M --time={resources.time_min} --output={SLURM_OUTPUT:q}"
cluster-status: status.py
cluster-cancel: scancel
jobs: 500
keep-going: true
rerun-incomplete: true
latency-wait: 30
max-status-checks-per-second: 2
max-jobs-per-second: 10
