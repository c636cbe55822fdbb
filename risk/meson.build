# SPDX-License-Identifier: GPL-3.0-or-later
# risk module: grows in its own issue.
