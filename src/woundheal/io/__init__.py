"""Files: the base layer under every other package (it imports nothing else from woundheal).

:mod:`.atomic` writes every output atomically (a temporary name beside the target, then a
rename); :mod:`.netcdf` writes netCDF files atomically with netCDF-safe attributes, and reads and
writes the figure-summary file (one netCDF group per sweep) that the pipeline writes and the
figures, claims and studies read.
"""
