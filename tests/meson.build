# SPDX-License-Identifier: GPL-3.0-or-later
subdir('mesh')
subdir('solver')
subdir('vessel')
subdir('risk')
subdir('catalogue')
