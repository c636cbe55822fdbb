# SPDX-License-Identifier: GPL-3.0-or-later
# solver module: grows in its own issue.
