<ui width="320" height="200" background="#c8c8c8" legibility-guard="true">
  <style selector=".quiet" legibility-guard="false"/>
  <column padding="12" spacing="8">
    <label text="Guarded" color="#ffffff"/>
    <label class="quiet" text="Opted out by a style" color="#ffffff"/>
    <button text="Own" legibility-guard="false"><state name="hovered" legibility-guard="true"/></button>
    <text-field placeholder="Type" legibility-guard="false"/>
    <label text="Bad" legibility-guard="maybe"/>
  </column>
</ui>
