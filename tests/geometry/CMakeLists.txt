# geometry tests
