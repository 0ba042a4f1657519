#!/usr/bin/env bash
# One crashsweep worker on every node of a Slurm allocation, each with the node's CPUs as its
# slots, against a coordinator that runs elsewhere (a login node, a service host):
#   sbatch --nodes=8 --time=04:00:00 crashsweep-workers.sbatch COORDINATOR_HOST
# The workers discover the coordinator by unicast (share/crashsweep/cyclonedds/unicast.xml with
# CRASHSWEEP_PEER=COORDINATOR_HOST) on the domain $CRASHSWEEP_DOMAIN (default 0), with the pool
# secret $CRASHSWEEP_SECRET_FILE if it is set (a file on a shared file system, mode 600). When
# the allocation ends, Slurm's SIGTERM stops each worker; the cases it held go back to the pool
# with its liveliness. The programs are found on PATH, or in $CRASHSWEEP_BIN_DIR.
#SBATCH --job-name=crashsweep-workers
#SBATCH --ntasks-per-node=1
#SBATCH --output=crashsweep-workers-%j.log
set -euo pipefail

coordinator=${1:?"usage: sbatch [--nodes=N] crashsweep-workers.sbatch COORDINATOR_HOST"}
bin_dir=${CRASHSWEEP_BIN_DIR:-$(dirname "$(command -v crashsweep-worker)")}
worker=$bin_dir/crashsweep-worker
[ -x "$worker" ] || { echo "crashsweep-workers: no crashsweep-worker in $bin_dir" >&2; exit 2; }
share_dir=$(cd "$bin_dir/../share/crashsweep" && pwd)

export CRASHSWEEP_PEER=$coordinator
export CYCLONEDDS_URI=${CYCLONEDDS_URI:-file://$share_dir/cyclonedds/unicast.xml}
export CRASHSWEEP_DOMAIN=${CRASHSWEEP_DOMAIN:-0}

echo "crashsweep-workers: job $SLURM_JOB_ID, ${SLURM_JOB_NUM_NODES:-1} node(s), coordinator $coordinator, domain $CRASHSWEEP_DOMAIN"
# one task per node; each worker takes the CPUs Slurm gave it on its node (its affinity, which
# crashsweep-worker reads by itself), and is named after the job and the node
exec srun --ntasks-per-node=1 --kill-on-bad-exit=0 bash -c \
  'exec "$0" --id "slurm-$SLURM_JOB_ID-$SLURMD_NODENAME"' "$worker"
