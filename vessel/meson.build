# SPDX-License-Identifier: GPL-3.0-or-later
# vessel module: grows in its own issue.
