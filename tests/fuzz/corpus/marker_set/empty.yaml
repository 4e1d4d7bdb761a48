markers: []
