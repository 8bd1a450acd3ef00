preset: swarmathon-prelim-rocks
name: rocks
