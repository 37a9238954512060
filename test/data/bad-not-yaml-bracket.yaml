<html>
  <body> ]] {{
