# gather tests (issue 4)
