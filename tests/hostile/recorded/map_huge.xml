<Trial>
  <Lines>
    <Line x1="0" y1="0" x2="1e400" y2="0" />
  </Lines>
</Trial>
