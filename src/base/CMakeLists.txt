# Errors (bad input, solver failure), allowed ranges, tables, edit distance, output rounding, CSV fields: no dependencies.
rebdyn_library(base SOURCES errors.cc table.cc range.cc edit_distance.cc stored_rounding.cc csv_text.cc)
