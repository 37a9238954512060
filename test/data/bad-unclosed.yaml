name: mini
links: [1, 2
sex: male
