name: [unclosed
duration: 2
