# Sourced by the scenes' run.sh: sets LMP and the MPI launcher array MPI for
# NP ranks (empty for 1), with the flags root needs.
LMP=${LMP:-../../build/lmp}
export OMP_NUM_THREADS=1
MPI=()
if [ "${NP:-1}" -gt 1 ]; then
  MPI=(mpirun -np "$NP" --oversubscribe)
  [ "$(id -u)" = 0 ] && MPI+=(--allow-run-as-root)
fi
