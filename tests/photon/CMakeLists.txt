# photon tests (issue 3)
