<Trial>
  <Lines>
    <Line x1="0" y1="0" x2="4" />
  </Lines>
</Trial>
