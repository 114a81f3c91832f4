# SPDX-License-Identifier: LGPL-3.0-or-later
# The pure-python parts of the case runner (tools/couplet_case.py, tools/couplet_post.py):
# signal analysis on synthetic data, the table reader on real coupling logs, the quick copy
# of a coupling config. Standard library only; no build product needed.
add_test(NAME tools.couplet-case
         COMMAND python3 -m unittest tools/test_couplet_case.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.couplet-case PROPERTIES LABELS unit TIMEOUT 60
                     ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
