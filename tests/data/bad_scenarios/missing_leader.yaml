name: bad
duration: 2.0
