# A case file with nothing but comments (found by fuzz_case_reader, issue
# 14: the message had no position).
# expect: empty_file\.yaml:1:1: error: the file holds no YAML mapping; a case file is a mapping with the sections problem, mesh, bodies
