# Sourced by the scenes' run.sh: sets LMP and the MPI launcher array MPI for
# NP ranks (empty for 1), with the flags root needs.
LMP=${LMP:-../../build/lmp}
export OMP_NUM_THREADS=1
# (a program started without mpirun is an Open MPI singleton, for which
# Open MPI 4 first starts a helper daemon; "isolated" skips it: 0.2 s less
# per serial run, 0.47 -> 0.28 s for an empty deck on the project's machine.
# Other MPI libraries ignore the variable.)
export OMPI_MCA_ess_singleton_isolated=${OMPI_MCA_ess_singleton_isolated:-1}
MPI=()
# (a singleton is one process on one machine: Open MPI's ob1 messaging
# layer, without probing for UCX first, starts it 0.2 s faster, 0.23 ->
# 0.03 s for an empty deck; not for mpirun, where on a cluster it would
# leave InfiniBand out)
[ "${NP:-1}" -gt 1 ] || export OMPI_MCA_pml=${OMPI_MCA_pml:-ob1}
if [ "${NP:-1}" -gt 1 ]; then
  MPI=(mpirun -np "$NP" --oversubscribe)
  [ "$(id -u)" = 0 ] && MPI+=(--allow-run-as-root)
fi
