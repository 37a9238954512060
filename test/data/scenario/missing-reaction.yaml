body: ../../../models/humanoid.yaml
ranges: ../../../models/ranges/adult-30-50.yaml
duration: 1.0
floor: {stiffness: 5.0e4, damping: 150, friction: 0.8}
