# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Source this file to use the build tree's `rbfknn` Python package from Debian's
# /usr/bin/python3, pvpython or pvbatch:  . Scripts/env.sh
# It adds <build>/lib/python3.11/site-packages (the folder holding rbfknn/) to PYTHONPATH.
_rbfknn_top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
for _rbfknn_dir in "${RBFKNN_BUILD_DIR:-$_rbfknn_top/build}"/lib/python3*/site-packages; do
  export PYTHONPATH="$_rbfknn_dir${PYTHONPATH:+:$PYTHONPATH}"
done
unset _rbfknn_top _rbfknn_dir
