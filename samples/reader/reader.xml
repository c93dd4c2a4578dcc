<?xml version="1.0" encoding="UTF-8"?>
<!-- A reading screen: an article card whose headline and summary wrap to the card's width (the summary clamped
     to four lines with an ellipsis), a side column of topic chips that wrap onto lines, a Hebrew caption that
     starts at its right edge, and plain flat backgrounds with no material behind the text. Snapshot cases render
     it in the studio and at sunset. -->
<ui width="640" height="420" background="#0f1217">
  <lighting source="default"/>
  <style selector=".chip" background="#26303d" corner-radius="12" padding="6"/>
  <style selector=".chip-text" font-size="13" font-weight="normal" color="#d5deea"/>
  <row width="fill" height="fill" padding="20" spacing="16">
    <column id="article" width="fill" height="fill" background="#1a2029" corner-radius="18" padding="20" spacing="10">
      <label font-size="12" font-weight="normal" color="#8fa3bf">TODAY · 08:40 · 4 MIN READ</label>
      <label id="headline" width="fill" font-size="24" color="#eef2f7" wrap="true" line-height="1.1">
        Glass and light: how an interface can read the room it is in
      </label>
      <label id="summary" width="fill" font-size="15" font-weight="normal" color="#c3ccd8" wrap="true"
             line-height="1.35" max-lines="4">
        Every button, slider and panel is lit by the environment the camera sees, so chrome shows the window
        behind you and frosted glass softens the lamp above. The lighting is baked into a few small maps each
        frame, and the widgets read them as real materials do, which is why a gold button looks warm at sunset
        and cool under an office ceiling, and why the text on it stays legible either way.
      </label>
      <spacer height="fill"/>
      <row width="fill" spacing="10" align="center" justify="space-between">
        <button id="read" material="gold" corner-radius="20" height="44" font-size="16" color="#2e2004"
                min-width="120" max-width="150">Read</button>
        <button id="save" material="chrome" corner-radius="20" height="44" font-size="16" color="#15181c"
                font-weight="normal" min-width="120" max-width="150">Save</button>
      </row>
    </column>
    <column width="220" height="fill" spacing="12">
      <column width="fill" background="#1a2029" corner-radius="14" padding="12" spacing="8">
        <label font-size="14" color="#eef2f7">Topics</label>
        <row id="topics" width="196" spacing="6" wrap="true">
          <stack class="chip"><label class="chip-text">Lighting</label></stack>
          <stack class="chip"><label class="chip-text">Materials</label></stack>
          <stack class="chip"><label class="chip-text">Glass</label></stack>
          <stack class="chip"><label class="chip-text">Cameras</label></stack>
          <stack class="chip"><label class="chip-text">Text</label></stack>
        </row>
      </column>
      <column width="fill" height="fill" background="#1a2029" corner-radius="14" padding="12" spacing="8"
              justify="center">
        <label width="fill" font-size="17" color="#eef2f7">שלום עולם · سلام</label>
        <label width="fill" font-size="13" font-weight="normal" color="#aab6c6" wrap="true" text-align="center">
          Hebrew and Arabic captions start at their right edge
        </label>
        <label width="fill" font-size="13" font-weight="normal" color="#aab6c6" text-align="end">end-aligned</label>
      </column>
    </column>
  </row>
</ui>
