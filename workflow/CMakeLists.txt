# The cohort workflow (Snakefile, its Python module and the Slurm profile), installed for
# `snakemake -s /usr/share/plasticfit/workflow/Snakefile ...`; Snakemake itself is suggested.
install(FILES Snakefile cohort.py DESTINATION ${CMAKE_INSTALL_DATADIR}/plasticfit/workflow)
install(FILES profiles/slurm/config.yaml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/plasticfit/workflow/profiles/slurm)
install(PROGRAMS profiles/slurm/status.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/plasticfit/workflow/profiles/slurm)
