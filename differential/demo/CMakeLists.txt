# The chapter's demo as a command, transforms_demo (issue 7). Filled in next.
