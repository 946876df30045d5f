# Snakemake's own Slurm back end (snakemake >= 7.19, `--slurm`): each job is
# one sbatch submission with the threads and mem_mb its rule declares.
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm \
#     --directory DIR --config example=booster params=workflow/params/booster.tsv
# Set your account and partition below. Not tested here (no cluster);
# workflow/README.md says what the local runs check.
slurm: true
jobs: 100
keep-going: true
latency-wait: 60
rerun-incomplete: true
printshellcmds: false
default-resources:
  - slurm_account=YOUR_ACCOUNT
  - slurm_partition=YOUR_PARTITION
  - runtime=30
  - mem_mb=4000
